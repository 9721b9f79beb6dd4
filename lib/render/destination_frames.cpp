// Destination frames: canonical boxes to pixel rectangles, rasterised by exact area coverage.
#include "render/destination_frames.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "image/srgb.h"

namespace pv {

namespace {

// A rectangle in pixel coordinates: x right from the left edge, y down from the top; pixel (i, j)
// covers [i, i + 1] x [j, j + 1].
struct PixelRect {
  float x0, y0, x1, y1;
};

// Canonical x_s, y_s in [-1, 1] (y up) to the image's pixel coordinates (docs/CONVENTIONS.md).
PixelRect to_pixels(const ScreenBox& b, int width, int height) {
  return {(b.min.x + 1.0f) * 0.5f * static_cast<float>(width), (1.0f - b.max.y) * 0.5f * static_cast<float>(height),
          (b.max.x + 1.0f) * 0.5f * static_cast<float>(width), (1.0f - b.min.y) * 0.5f * static_cast<float>(height)};
}

PixelRect grown(const PixelRect& r, float by) { return {r.x0 - by, r.y0 - by, r.x1 + by, r.y1 + by}; }

// The area of pixel (i, j) inside r (0 for an empty r).
float overlap(const PixelRect& r, int i, int j) {
  const float w = std::min(r.x1, i + 1.0f) - std::max(r.x0, static_cast<float>(i));
  const float h = std::min(r.y1, j + 1.0f) - std::max(r.y0, static_cast<float>(j));
  return w > 0.0f && h > 0.0f ? w * h : 0.0f;
}

void draw_frame(Image& image, const PixelRect& box, const DestinationFrames& frames) {
  const PixelRect outer = grown(box, 0.5f * frames.width), inner = grown(box, -0.5f * frames.width);
  const int i0 = std::max(0, static_cast<int>(std::floor(outer.x0)));
  const int i1 = std::min(image.width, static_cast<int>(std::ceil(outer.x1)));
  const int j0 = std::max(0, static_cast<int>(std::floor(outer.y0)));
  const int j1 = std::min(image.height, static_cast<int>(std::ceil(outer.y1)));
  for (int j = j0; j < j1; ++j)
    for (int i = i0; i < i1; ++i) {
      const float a = std::clamp(overlap(outer, i, j) - overlap(inner, i, j), 0.0f, 1.0f);
      if (a <= 0.0f) continue;
      float* px = &image.rgba[(static_cast<size_t>(j) * static_cast<size_t>(image.width) + static_cast<size_t>(i)) * 4];
      for (int c = 0; c < 3; ++c) px[c] = frames.color[c] * a + px[c] * (1.0f - a);
      px[3] = a + px[3] * (1.0f - a);
    }
}

}  // namespace

std::vector<ScreenBox> destination_frame_boxes(const LayoutResult& layout) {
  std::vector<ScreenBox> boxes;
  for (const WidgetDestination& w : layout.widgets) {
    const ScreenBox& b = w.box;
    const bool finite = std::isfinite(b.min.x) && std::isfinite(b.min.y) && std::isfinite(b.max.x) &&
                        std::isfinite(b.max.y);
    if (w.placement != Placement::Unplaced && finite) boxes.push_back(b);
  }
  return boxes;
}

void draw_destination_frames(Image& image, const std::vector<ScreenBox>& boxes, const DestinationFrames& frames) {
  if (image.rgba.size() != static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 4) return;
  for (const ScreenBox& b : boxes) draw_frame(image, to_pixels(b, image.width, image.height), frames);
}

std::string destination_frames_svg(const std::vector<ScreenBox>& boxes, const DestinationFrames& frames, int width,
                                   int height) {
  const auto code = [&](int c) {
    return static_cast<int>(std::lround(255.0f * linear_to_srgb(std::clamp(frames.color[c], 0.0f, 1.0f))));
  };
  char color[8];
  std::snprintf(color, sizeof color, "#%02x%02x%02x", code(0), code(1), code(2));
  std::string out;
  char rect[192];
  for (const ScreenBox& b : boxes) {
    const PixelRect r = to_pixels(b, width, height);
    std::snprintf(rect, sizeof rect,
                  "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"none\" stroke=\"%s\" "
                  "stroke-width=\"%.2f\"/>\n",
                  r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0, color, frames.width);
    out += rect;
  }
  return out;
}

}  // namespace pv
