// OSMesa context: Mesa's software rasteriser without any window system. Rendering goes to
// framebuffer objects; the 1x1 client buffer only satisfies OSMesaMakeCurrent.
// context.h (glcorearb.h) first: osmesa.h pulls in GL/gl.h, which would hide its 1.0/1.1 typedefs.
#include "gpu/context.h"

#include <GL/osmesa.h>

#include <array>
#include <cstdlib>

namespace pv {
namespace {

class OSMesaGlContext : public GlContext {
 public:
  explicit OSMesaGlContext(OSMesaContext context) : context_(context) {}
  ~OSMesaGlContext() override { OSMesaDestroyContext(context_); }
  std::string setup() {
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) return "OSMesaMakeCurrent failed";
    info_.backend = "osmesa";
    return finish_setup([](const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); });
  }

 private:
  OSMesaContext context_;
  std::array<unsigned char, 4> buffer_{};
};

}  // namespace

std::unique_ptr<GlContext> try_osmesa_context(std::vector<std::string>& tried) {
  // Mesa 22's OSMesaCreateContextAttribs crashes when GALLIUM_DRIVER names a driver it cannot
  // load; OSMesa only has the software rasterisers, so refuse anything else up front.
  if (const char* driver = std::getenv("GALLIUM_DRIVER")) {
    const std::string name = driver;
    if (name != "llvmpipe" && name != "softpipe") {
      tried.push_back("osmesa: GALLIUM_DRIVER=" + name + " is not llvmpipe or softpipe");
      return nullptr;
    }
  }
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         4,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         5,
                         0};
  OSMesaContext raw = OSMesaCreateContextAttribs(attribs, nullptr);
  if (raw == nullptr) {
    tried.push_back("osmesa: OSMesaCreateContextAttribs(4.5 core) failed");
    return nullptr;
  }
  auto context = std::make_unique<OSMesaGlContext>(raw);
  const std::string error = context->setup();
  if (error.empty()) return context;
  tried.push_back("osmesa: " + error);
  return nullptr;
}

}  // namespace pv
