// polyview gpu: the offscreen framebuffer (multisampled color + depth, resolved to a single-sample
// framebuffer) and its readback into an Image. Kept across frames; rebuilt only when its size changes.
#pragma once

#include "gpu/gl_api.h"
#include "image/image.h"

namespace pv {

struct TargetFormat {
  int width = 0;
  int height = 0;
  int samples = 1;          // 1 = no multisampling
  bool float32 = false;     // RGBA32F color instead of RGBA16F
  bool operator==(const TargetFormat&) const = default;
};

class RenderTarget {
 public:
  explicit RenderTarget(const GlApi& gl) : gl_(gl) {}
  ~RenderTarget() { release(); }
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  // Binds the draw framebuffer (creating it when the format changed) and clears it.
  void begin(const TargetFormat& format, const float background[4]);
  // Resolves the samples and reads color (and screen depth z_s in [0,1] when asked), top row first.
  void read(Image& image, std::vector<float>* screen_depth);

 private:
  void create(const TargetFormat& format);
  void release();
  const GlApi& gl_;
  TargetFormat format_;
  GLuint draw_fbo_ = 0, resolve_fbo_ = 0;
  GLuint draw_color_ = 0, draw_depth_ = 0, resolve_color_ = 0, resolve_depth_ = 0;
};

}  // namespace pv
