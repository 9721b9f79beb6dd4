// polyview ibr: step 2 of the morph (novel_view_warp.h) for one view: its object's pixels placed
// in the novel view by their inverse depths and rasterised as a mesh of the pixel grid (two
// triangles per 2x2 pixels, s interpolated, larger s wins), so a stretched surface gets no cracks
// and a farther one does not show through it.
#pragma once

#include <climits>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "ibr/novel_view_warp.h"
#include "ibr/prepared_triangle.h"

namespace pv {

// A pixel rectangle, bounds inclusive; empty until a pixel is added.
struct PixelBox {
  int x0 = INT_MAX, y0 = INT_MAX, x1 = INT_MIN, y1 = INT_MIN;  // inclusive
  void add(int x, int y) { x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y); }
  void add(const PixelBox& b) {
    if (!b.empty()) add(b.x0, b.y0), add(b.x1, b.y1);
  }
  bool empty() const { return x1 < x0; }
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
};

// floor and ceil to int without a libm call (the build targets baseline x86-64, without SSE4.1's
// roundss); for |x| < 2^31, which every position here is (view_object drops wild ones).
inline int floor_int(float x) {
  const int i = static_cast<int>(x);
  return i - (x < static_cast<float>(i));
}
inline int ceil_int(float x) {
  const int i = static_cast<int>(x);
  return i + (x > static_cast<float>(i));
}

// A homography applied to a pixel.
inline glm::vec2 apply(const glm::mat3& H, float x, float y) {
  const glm::vec3 q = H * glm::vec3(x, y, 1.0f);
  return glm::vec2(q.x, q.y) / q.z;
}

// One rectified view's object: s over `source` (rectified pixels; NaN = not warped) and where
// each of those pixels lands in the output.
struct ViewObject {
  PixelBox source;
  std::vector<float> s;
  std::vector<glm::vec2> at;
  PixelBox target;  // the output pixels its cells can reach (clipped to the output)
};

// View k of `p` (alpha > 0 in p.rectified[k]; its silhouette's border without an s given its
// neighbours') placed by `warp`.
ViewObject view_object(const PreparedTriangle& p, int k, const NovelWarp& warp);

// Part of one view forward-warped: inverse depth over the work box of the output (0 = none).
struct DepthTile {
  const PixelBox* box = nullptr;
  std::vector<float> s;
  void write(int x, int y, float value) {
    if (x < box->x0 || y < box->y0 || x > box->x1 || y > box->y1) return;
    float& target = s[size_t(y - box->y0) * box->width() + size_t(x - box->x0)];
    if (value > target) target = value;
  }
};

// Source rows [row_begin, row_end) of `o` forward-warped into `d` (whose s is sized and zeroed):
// every 2x2 cell of object pixels whose top row is there, as two triangles, unless the cell is
// stretched past 3 times its size (`magnification` output pixels per source pixel unwarped): a
// depth edge opening, not a surface; the pixels of those rows in no such cell splat to their
// nearest output pixel.
void warp_rows(const ViewObject& o, int row_begin, int row_end, float magnification, DepthTile& d);

}  // namespace pv
