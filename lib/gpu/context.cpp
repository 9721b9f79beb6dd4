#include "gpu/context.h"

#include "core/error.h"
#include "core/event_log.h"

namespace pv {

std::string GlContext::finish_setup(GlProcLoader loader) {
  if (const char* missing = load_gl_api(gl_, loader)) return std::string("missing ") + missing;
  auto str = [&](GLenum e) {
    const GLubyte* s = gl_.GetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
  };
  info_.vendor = str(GL_VENDOR);
  info_.renderer = str(GL_RENDERER);
  info_.version = str(GL_VERSION);
  info_.glsl_version = str(GL_SHADING_LANGUAGE_VERSION);
  GLint major = 0, minor = 0;
  gl_.GetIntegerv(GL_MAJOR_VERSION, &major);
  gl_.GetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 45) return "OpenGL " + info_.version + " is below 4.5 core";
  gl_.GetIntegerv(GL_MAX_SAMPLES, &info_.max_samples);
  gl_.GetIntegerv(GL_MAX_TEXTURE_SIZE, &info_.max_texture_size);
  gl_.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &info_.max_renderbuffer_size);
  gl_.GetIntegerv(GL_MAX_UNIFORM_BLOCK_SIZE, &info_.max_uniform_block_size);
  return "";
}

namespace {

class BorrowedGlContext : public GlContext {
 public:
  explicit BorrowedGlContext(const GlContext& owner) {
    gl_ = owner.gl();
    info_ = owner.info();
  }
};

}  // namespace

std::unique_ptr<GlContext> borrow_gl_context(const GlContext& owner) {
  return std::make_unique<BorrowedGlContext>(owner);
}

std::unique_ptr<GlContext> create_gl_context(Backend backend) {
  std::vector<std::string> tried;
  std::unique_ptr<GlContext> context;
  if (backend != Backend::OSMesa) context = try_egl_contexts(tried);
  if (!context && backend != Backend::Egl) context = try_osmesa_context(tried);
  if (context) {
    // In --log json, which backend served and what it tried first: a silent EGL -> OSMesa
    // fallback shows here.
    const ContextInfo& info = context->info();
    log_json_event("gl_context", {{"backend", info.backend},
                                  {"device", info.device},
                                  {"gl_renderer", info.renderer},
                                  {"gl_version", info.version},
                                  {"tried", tried}});
    return context;
  }
  std::string message =
      "no usable OpenGL 4.5 core context (backend " + std::string(enum_name(backend)) + "); tried:";
  for (const std::string& t : tried) message += " [" + t + "]";
  throw RuntimeFailure(message);
}

}  // namespace pv
