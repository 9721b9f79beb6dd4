// EGL offscreen contexts: the device platform (EGL_EXT_platform_device) and Mesa's surfaceless
// platform. No surface is made: rendering goes to framebuffer objects.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <string>

#include "gpu/context.h"

namespace pv {
namespace {

class EglContext : public GlContext {
 public:
  EglContext(EGLDisplay display, EGLContext context) : display_(display), context_(context) {}
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  std::string setup(std::string backend, std::string device) {
    info_.backend = std::move(backend);
    info_.device = std::move(device);
    return finish_setup([](const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); });
  }

 private:
  EGLDisplay display_;
  EGLContext context_;
};

bool has_extension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

// Initialises `display` and makes a current 4.5 core context on it; "" on success.
std::string make_current_context(EGLDisplay display, EGLContext& context) {
  if (display == EGL_NO_DISPLAY) return "no display";
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) return "eglInitialize failed";
  if (!has_extension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context")) {
    eglTerminate(display);
    return "no EGL_KHR_surfaceless_context";
  }
  // EGL_SURFACE_TYPE defaults to windows, which offscreen platforms lack: ask for pbuffer configs.
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  eglBindAPI(EGL_OPENGL_API);
  if (!eglChooseConfig(display, config_attribs, &config, 1, &count) || count == 0) {
    eglTerminate(display);
    return "no OpenGL config";
  }
  const EGLint context_attribs[] = {
      EGL_CONTEXT_MAJOR_VERSION,           4,       EGL_CONTEXT_MINOR_VERSION, 5, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT) {
    eglTerminate(display);
    return "eglCreateContext(4.5 core) failed";
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    eglDestroyContext(display, context);
    eglTerminate(display);
    return "eglMakeCurrent failed";
  }
  return "";
}

std::unique_ptr<GlContext> try_display(EGLDisplay display, const std::string& backend, const std::string& device,
                                       std::vector<std::string>& tried) {
  EGLContext context = EGL_NO_CONTEXT;
  std::string error = make_current_context(display, context);
  if (error.empty()) {
    auto result = std::make_unique<EglContext>(display, context);
    error = result->setup(backend, device);
    if (error.empty()) return result;
  }
  tried.push_back(backend + (device.empty() ? "" : " " + device) + ": " + error);
  return nullptr;
}

struct EglDevice {
  EGLDeviceEXT handle;
  bool software;
  std::string name;
};

std::vector<EglDevice> list_devices() {
  std::vector<EglDevice> devices;
  auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto query_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
  if (!query_devices || !query_string) return devices;
  EGLDeviceEXT handles[16];
  EGLint count = 0;
  if (!query_devices(16, handles, &count)) return devices;
  for (EGLint i = 0; i < count; ++i) {
    const char* ext = query_string(handles[i], EGL_EXTENSIONS);
    const bool software = has_extension(ext, "EGL_MESA_device_software");
    const char* node =
        has_extension(ext, "EGL_EXT_device_drm") ? query_string(handles[i], EGL_DRM_DEVICE_FILE_EXT) : nullptr;
    std::string name = node ? node : (software ? "software" : "device " + std::to_string(i));
    devices.push_back({handles[i], software, name});
  }
  return devices;
}

}  // namespace

std::unique_ptr<GlContext> try_egl_contexts(std::vector<std::string>& tried) {
  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!client_ext || !get_platform_display) {
    tried.push_back("egl: no client extensions / eglGetPlatformDisplayEXT");
    return nullptr;
  }
  const std::vector<EglDevice> devices =
      has_extension(client_ext, "EGL_EXT_platform_device") ? list_devices() : std::vector<EglDevice>{};
  // A hardware device first, then Mesa's surfaceless platform, then the software device.
  for (const EglDevice& d : devices) {
    if (d.software) continue;
    auto display = get_platform_display(EGL_PLATFORM_DEVICE_EXT, d.handle, nullptr);
    if (auto c = try_display(display, "egl-device", d.name, tried)) return c;
  }
  if (has_extension(client_ext, "EGL_MESA_platform_surfaceless")) {
    auto display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (auto c = try_display(display, "egl-surfaceless", "", tried)) return c;
  } else {
    tried.push_back("egl-surfaceless: EGL_MESA_platform_surfaceless not offered");
  }
  for (const EglDevice& d : devices) {
    if (!d.software) continue;
    auto display = get_platform_display(EGL_PLATFORM_DEVICE_EXT, d.handle, nullptr);
    if (auto c = try_display(display, "egl-device", d.name, tried)) return c;
  }
  if (devices.empty()) tried.push_back("egl-device: no EGL devices");
  return nullptr;
}

}  // namespace pv
