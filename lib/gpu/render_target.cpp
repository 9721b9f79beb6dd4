#include "gpu/render_target.h"

#include <cstring>
#include <string>

#include "core/error.h"

namespace pv {
namespace {

GLuint make_renderbuffer(const GlApi& gl, GLenum internal, int samples, int w, int h) {
  GLuint rb = 0;
  gl.CreateRenderbuffers(1, &rb);
  gl.NamedRenderbufferStorageMultisample(rb, samples > 1 ? samples : 0, internal, w, h);
  return rb;
}

GLuint make_framebuffer(const GlApi& gl, GLuint color, GLuint depth) {
  GLuint fbo = 0;
  gl.CreateFramebuffers(1, &fbo);
  gl.NamedFramebufferRenderbuffer(fbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  gl.NamedFramebufferRenderbuffer(fbo, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  const GLenum status = gl.CheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw RuntimeFailure("framebuffer incomplete (status " + std::to_string(status) + ")");
  return fbo;
}

// GL reads bottom row first; images are top row first.
void flip_rows(float* data, int width, int height, int channels) {
  const size_t row = static_cast<size_t>(width) * channels;
  std::vector<float> tmp(row);
  for (int y = 0; y < height / 2; ++y) {
    float* a = data + row * y;
    float* b = data + row * (height - 1 - y);
    std::memcpy(tmp.data(), a, row * sizeof(float));
    std::memcpy(a, b, row * sizeof(float));
    std::memcpy(b, tmp.data(), row * sizeof(float));
  }
}

}  // namespace

namespace {

// Format of extra attachment k (1..6) when the target has it, else 0.
GLenum extra_format(const TargetFormat& f, int k) {
  if (k == 1) return f.depth_bits ? GL_R32UI : 0;
  if (k == 2) return f.dominant ? GL_R32I : 0;
  return f.weights ? GL_RGBA32F : 0;
}

// Color attachment k feeds draw buffer k (the fragment output's location); absent ones get none.
void attach_extras(const GlApi& gl, GLuint fbo, const TargetFormat& f, const GLuint* extras) {
  GLenum buffers[7] = {GL_COLOR_ATTACHMENT0};
  for (int k = 1; k <= 6; ++k) {
    const bool present = extra_format(f, k) != 0;
    if (present) gl.NamedFramebufferRenderbuffer(fbo, GL_COLOR_ATTACHMENT0 + k, GL_RENDERBUFFER, extras[k - 1]);
    buffers[k] = present ? GL_COLOR_ATTACHMENT0 + k : GL_NONE;
  }
  gl.NamedFramebufferDrawBuffers(fbo, 7, buffers);
}

}  // namespace

void RenderTarget::create(const TargetFormat& f) {
  release();
  const GLenum color_format = f.float32 ? GL_RGBA32F : GL_RGBA16F;
  // 24-bit fixed depth: llvmpipe's native Z format (measured ~8% faster per frame than 32F), and
  // no less precise here: 32F depth near 1.0 also has a 24-bit mantissa.
  const GLenum depth_format = GL_DEPTH_COMPONENT24;
  draw_color_ = make_renderbuffer(gl_, color_format, f.samples, f.width, f.height);
  draw_depth_ = make_renderbuffer(gl_, depth_format, f.samples, f.width, f.height);
  for (int k = 1; k <= kExtras; ++k)
    if (const GLenum e = extra_format(f, k)) {
      draw_extra_[k - 1] = make_renderbuffer(gl_, e, f.samples, f.width, f.height);
      if (f.samples > 1) resolve_extra_[k - 1] = make_renderbuffer(gl_, e, 1, f.width, f.height);
    }
  draw_fbo_ = make_framebuffer(gl_, draw_color_, draw_depth_);
  attach_extras(gl_, draw_fbo_, f, draw_extra_);
  if (f.samples > 1) {
    resolve_color_ = make_renderbuffer(gl_, color_format, 1, f.width, f.height);
    resolve_depth_ = make_renderbuffer(gl_, depth_format, 1, f.width, f.height);
    resolve_fbo_ = make_framebuffer(gl_, resolve_color_, resolve_depth_);
    attach_extras(gl_, resolve_fbo_, f, resolve_extra_);
  }
  for (GLuint fbo : {draw_fbo_, resolve_fbo_})
    if (fbo && gl_.CheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RuntimeFailure("framebuffer with extra attachments incomplete");
  format_ = f;
}

void RenderTarget::release() {
  const GLuint fbos[] = {draw_fbo_, resolve_fbo_};
  const GLuint rbs[] = {draw_color_, draw_depth_, resolve_color_, resolve_depth_};
  if (draw_fbo_) gl_.DeleteFramebuffers(2, fbos);
  if (draw_color_) gl_.DeleteRenderbuffers(4, rbs);
  gl_.DeleteRenderbuffers(kExtras, draw_extra_);
  gl_.DeleteRenderbuffers(kExtras, resolve_extra_);
  for (int k = 0; k < kExtras; ++k) draw_extra_[k] = resolve_extra_[k] = 0;
  draw_fbo_ = resolve_fbo_ = draw_color_ = draw_depth_ = resolve_color_ = resolve_depth_ = 0;
  format_ = {};
}

void RenderTarget::begin(const TargetFormat& format, const float background[4]) {
  if (!(format == format_) || draw_fbo_ == 0) create(format);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
  gl_.Viewport(0, 0, format.width, format.height);
  const float one = 1.0f;
  gl_.ClearNamedFramebufferfv(draw_fbo_, GL_COLOR, 0, background);
  gl_.ClearNamedFramebufferfv(draw_fbo_, GL_DEPTH, 0, &one);
  if (format.depth_bits) {
    GLuint bits[4] = {0, 0, 0, 0};
    std::memcpy(&bits[0], &format.depth_clear, sizeof(float));
    gl_.ClearNamedFramebufferuiv(draw_fbo_, GL_COLOR, 1, bits);
  }
  if (format.dominant) {
    const GLint none[4] = {-1, -1, -1, -1};
    gl_.ClearNamedFramebufferiv(draw_fbo_, GL_COLOR, 2, none);
  }
  if (format.weights) {
    const float zero[4] = {0, 0, 0, 0};
    for (int k = 3; k <= 6; ++k) gl_.ClearNamedFramebufferfv(draw_fbo_, GL_COLOR, k, zero);
  }
}

namespace {

// Reads color attachment k of `fbo` as `channels` values of `type` per pixel, top row first.
template <typename T>
std::vector<T> read_attachment(const GlApi& gl, GLuint fbo, int k, int w, int h, GLenum format, GLenum type,
                               int channels) {
  std::vector<T> out(static_cast<size_t>(w) * h * channels);
  gl.NamedFramebufferReadBuffer(fbo, GL_COLOR_ATTACHMENT0 + k);
  gl.ReadPixels(0, 0, w, h, format, type, out.data());
  static_assert(sizeof(T) == sizeof(float));
  flip_rows(reinterpret_cast<float*>(out.data()), w, h, channels);
  return out;
}

}  // namespace

void RenderTarget::read(Image& image, bool screen_depth, TargetReadback& extras) {
  const int w = format_.width, h = format_.height;
  GLuint source = draw_fbo_;
  if (format_.samples > 1) {
    // Color averages the samples (alpha = coverage); depth and integer attachments take one
    // sample per pixel. Each attachment is blitted to its twin alone.
    for (int k = 0; k <= kExtras; ++k) {
      if (k > 0 && !extra_format(format_, k)) continue;
      gl_.NamedFramebufferReadBuffer(draw_fbo_, GL_COLOR_ATTACHMENT0 + k);
      const GLenum one[1] = {static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + k)};
      gl_.NamedFramebufferDrawBuffers(resolve_fbo_, 1, one);
      gl_.BlitNamedFramebuffer(draw_fbo_, resolve_fbo_, 0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    attach_extras(gl_, resolve_fbo_, format_, resolve_extra_);
    if (screen_depth)
      gl_.BlitNamedFramebuffer(draw_fbo_, resolve_fbo_, 0, 0, w, h, 0, 0, w, h, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    source = resolve_fbo_;
  }
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, source);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  image.width = w;
  image.height = h;
  image.rgba = read_attachment<float>(gl_, source, 0, w, h, GL_RGBA, GL_FLOAT, 4);
  if (screen_depth) {
    extras.screen_depth.resize(static_cast<size_t>(w) * h);
    gl_.ReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, extras.screen_depth.data());
    flip_rows(extras.screen_depth.data(), w, h, 1);
  }
  if (format_.depth_bits)
    extras.view_depth = read_attachment<float>(gl_, source, 1, w, h, GL_RED_INTEGER, GL_UNSIGNED_INT, 1);
  if (format_.dominant) extras.dominant = read_attachment<int>(gl_, source, 2, w, h, GL_RED_INTEGER, GL_INT, 1);
  if (format_.weights)
    for (int k = 0; k < 4; ++k)
      extras.weights[k] = read_attachment<float>(gl_, source, 3 + k, w, h, GL_RGBA, GL_FLOAT, 4);
  gl_.NamedFramebufferReadBuffer(source, GL_COLOR_ATTACHMENT0);
  const GLenum error = gl_.GetError();
  if (error != GL_NO_ERROR) throw RuntimeFailure("GL error " + std::to_string(error) + " reading the frame back");
}

}  // namespace pv
