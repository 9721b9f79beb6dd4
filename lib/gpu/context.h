// polyview gpu: the offscreen OpenGL 4.5 core context, through EGL (device platform or
// surfaceless) or OSMesa. One context per process, reused for every frame.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/enum_names.h"
#include "gpu/gl_api.h"

namespace pv {

enum class Backend { Auto, Egl, OSMesa };

// The one name table for backends, shared by the CLI, the scene and messages (core/enum_names.h).
inline constexpr const char* kBackendNames[] = {"auto", "egl", "osmesa"};
constexpr const auto& enum_names(Backend) { return kBackendNames; }

struct ContextInfo {
  std::string backend;  // "egl-device", "egl-surfaceless" or "osmesa"
  std::string device;   // EGL device description, when there is one
  std::string vendor, renderer, version, glsl_version;
  int max_samples = 0;
  int max_texture_size = 0;
  int max_renderbuffer_size = 0;
  int max_uniform_block_size = 0;
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  const GlApi& gl() const { return gl_; }
  const ContextInfo& info() const { return info_; }

 protected:
  GlApi gl_;
  ContextInfo info_;
  // Loads the GL table and fills info_; returns an error message or "".
  std::string finish_setup(GlProcLoader loader);
};

// Tries, for Auto: EGL hardware devices, EGL surfaceless, EGL software device, OSMesa.
// Throws RuntimeFailure listing every attempt and why it failed when none gives GL 4.5 core.
std::unique_ptr<GlContext> create_gl_context(Backend backend);

// A context that uses `owner`'s GL (current on the calling thread) without owning it: for a
// renderer made and dropped while its owner lives on (the Python module keeps one context warm
// for every scene a Renderer draws). Destroying it leaves the owner's context alone.
std::unique_ptr<GlContext> borrow_gl_context(const GlContext& owner);

// Attempts of one backend family; each appends "name: reason" to `tried` on failure.
std::unique_ptr<GlContext> try_egl_contexts(std::vector<std::string>& tried);
std::unique_ptr<GlContext> try_osmesa_context(std::vector<std::string>& tried);

}  // namespace pv
