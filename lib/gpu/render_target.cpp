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

void RenderTarget::create(const TargetFormat& f) {
  release();
  const GLenum color_format = f.float32 ? GL_RGBA32F : GL_RGBA16F;
  // 24-bit fixed depth: llvmpipe's native Z format (measured ~8% faster per frame than 32F), and
  // no less precise here: 32F depth near 1.0 also has a 24-bit mantissa.
  const GLenum depth_format = GL_DEPTH_COMPONENT24;
  draw_color_ = make_renderbuffer(gl_, color_format, f.samples, f.width, f.height);
  draw_depth_ = make_renderbuffer(gl_, depth_format, f.samples, f.width, f.height);
  draw_fbo_ = make_framebuffer(gl_, draw_color_, draw_depth_);
  if (f.samples > 1) {
    resolve_color_ = make_renderbuffer(gl_, color_format, 1, f.width, f.height);
    resolve_depth_ = make_renderbuffer(gl_, depth_format, 1, f.width, f.height);
    resolve_fbo_ = make_framebuffer(gl_, resolve_color_, resolve_depth_);
  }
  format_ = f;
}

void RenderTarget::release() {
  const GLuint fbos[] = {draw_fbo_, resolve_fbo_};
  const GLuint rbs[] = {draw_color_, draw_depth_, resolve_color_, resolve_depth_};
  if (draw_fbo_) gl_.DeleteFramebuffers(2, fbos);
  if (draw_color_) gl_.DeleteRenderbuffers(4, rbs);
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
}

void RenderTarget::read(Image& image, std::vector<float>* screen_depth) {
  const int w = format_.width, h = format_.height;
  GLuint source = draw_fbo_;
  if (format_.samples > 1) {
    // Color averages the samples (alpha = coverage); depth takes one sample per pixel.
    gl_.BlitNamedFramebuffer(draw_fbo_, resolve_fbo_, 0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    if (screen_depth)
      gl_.BlitNamedFramebuffer(draw_fbo_, resolve_fbo_, 0, 0, w, h, 0, 0, w, h, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    source = resolve_fbo_;
  }
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, source);
  gl_.NamedFramebufferReadBuffer(source, GL_COLOR_ATTACHMENT0);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  image.width = w;
  image.height = h;
  image.rgba.resize(static_cast<size_t>(w) * h * 4);
  gl_.ReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, image.rgba.data());
  flip_rows(image.rgba.data(), w, h, 4);
  if (screen_depth) {
    screen_depth->resize(static_cast<size_t>(w) * h);
    gl_.ReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, screen_depth->data());
    flip_rows(screen_depth->data(), w, h, 1);
  }
  const GLenum error = gl_.GetError();
  if (error != GL_NO_ERROR) throw RuntimeFailure("GL error " + std::to_string(error) + " reading the frame back");
}

}  // namespace pv
