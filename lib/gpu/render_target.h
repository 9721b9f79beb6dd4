// polyview gpu: the offscreen framebuffer (multisampled color + depth, resolved to a single-sample
// framebuffer) and its readback into an Image. Kept across frames; rebuilt only when its size changes.
#pragma once

#include "gpu/gl_api.h"
#include "image/image.h"

namespace pv {

struct TargetFormat {
  int width = 0;
  int height = 0;
  int samples = 1;       // 1 = no multisampling
  bool float32 = false;  // RGBA32F color instead of RGBA16F
  // Singh frames' extra attachments, at the fragment outputs' locations (shaders/mesh.frag).
  bool depth_bits = false;  // 1: R32UI, a float's bits (view depth); cleared to depth_clear
  bool dominant = false;    // 2: R32I, a camera index; cleared to -1
  bool weights = false;     // 3..6: RGBA32F, four weights each; cleared to 0
  float depth_clear = 0.0f;
  bool operator==(const TargetFormat&) const = default;
};

// What a frame reads back besides its color; each vector top row first, empty when not asked.
struct TargetReadback {
  std::vector<float> screen_depth;  // the depth buffer's z_s in [0, 1]
  std::vector<float> view_depth;    // the depth_bits attachment as floats
  std::vector<int> dominant;        // the dominant attachment
  std::vector<float> weights[4];    // the weight attachments, RGBA per pixel
};

class RenderTarget {
 public:
  explicit RenderTarget(const GlApi& gl) : gl_(gl) {}
  ~RenderTarget() { release(); }
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  // Binds the draw framebuffer (creating it when the format changed) and clears it.
  void begin(const TargetFormat& format, const float background[4]);
  // Resolves the samples and reads color, top row first, and the extras (screen depth when
  // asked, every extra attachment the format has). Integer attachments resolve to one sample.
  void read(Image& image, bool screen_depth, TargetReadback& extras);

 private:
  void create(const TargetFormat& format);
  void release();
  const GlApi& gl_;
  TargetFormat format_;
  GLuint draw_fbo_ = 0, resolve_fbo_ = 0;
  GLuint draw_color_ = 0, draw_depth_ = 0, resolve_color_ = 0, resolve_depth_ = 0;
  static constexpr int kExtras = 6;  // attachments 1..6
  GLuint draw_extra_[kExtras] = {}, resolve_extra_[kExtras] = {};
};

}  // namespace pv
