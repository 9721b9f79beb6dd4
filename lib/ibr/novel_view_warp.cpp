// The warp and blend of the morph (novel_view_warp.h): the three views' inverse depths
// forward-warped into the output (view_mesh_warp.h); the warp depends on s alone, so an output
// pixel's s says where its colour is in each view, sampled once from the original image; the
// three blend by weight with background votes; small holes fill.
#include "ibr/novel_view_warp.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "ibr/view_mesh_warp.h"

namespace pv {
namespace {

// Blend weight floor: a view of weight 0 (a direction on the triangle's edge) still fills
// pixels no other view sees, but is negligible wherever another view has a sample.
constexpr float kMinBlendWeight = 1e-3f;
// A view's image below this alpha where a sample's point falls in it shows background there.
constexpr float kBackgroundAlpha = 1.0f / 255.0f;

glm::mat3 to_float(const glm::dmat3& m) { return glm::mat3(m); }

// Bilinear premultiplied RGBA at (x, y); transparent outside the image.
inline void sample_bilinear(const Image& image, float x, float y, float out[4]) {
  if (!(std::abs(x) < 1e6f && std::abs(y) < 1e6f)) {
    out[0] = out[1] = out[2] = out[3] = 0.0f;
    return;
  }
  const int ix = floor_int(x), iy = floor_int(y);
  const float ax = x - static_cast<float>(ix), ay = y - static_cast<float>(iy);
  const float weights[4] = {(1 - ax) * (1 - ay), ax * (1 - ay), (1 - ax) * ay, ax * ay};
  out[0] = out[1] = out[2] = out[3] = 0.0f;
  for (int t = 0; t < 4; ++t) {
    const int sx = ix + (t & 1), sy = iy + (t >> 1);
    if (sx < 0 || sy < 0 || sx >= image.width || sy >= image.height) continue;
    const float* c = &image.rgba[(size_t(sy) * image.width + sx) * 4];
    for (int ch = 0; ch < 4; ++ch) out[ch] += weights[t] * c[ch];
  }
}

// Pixels of `known` inside `box` that lie in a gap of at most `size` pixels between known
// pixels along their row and along their column: holes inside the object, not the background.
std::vector<int> find_holes(const std::vector<uint8_t>& known, int width, const PixelBox& box, int size) {
  std::vector<uint8_t> flags(size_t(box.width()) * box.height(), 0);  // bit 0: short row gap; bit 1: column gap
  std::vector<int> last_row(box.width(), -1);                         // per column, the last known row
  for (int y = 0; y < box.height(); ++y) {
    int last_x = -1;
    for (int x = 0; x < box.width(); ++x) {
      if (!known[size_t(box.y0 + y) * width + size_t(box.x0 + x)]) continue;
      if (last_x >= 0 && x - last_x - 1 >= 1 && x - last_x - 1 <= size)
        for (int g = last_x + 1; g < x; ++g) flags[size_t(y) * box.width() + g] |= 1;
      if (last_row[x] >= 0 && y - last_row[x] - 1 >= 1 && y - last_row[x] - 1 <= size)
        for (int g = last_row[x] + 1; g < y; ++g) flags[size_t(g) * box.width() + x] |= 2;
      last_x = x;
      last_row[x] = y;
    }
  }
  std::vector<int> holes;
  for (int y = 0; y < box.height(); ++y)
    for (int x = 0; x < box.width(); ++x)
      if (flags[size_t(y) * box.width() + x] == 3) holes.push_back((box.y0 + y) * width + box.x0 + x);
  return holes;
}

// Where the three views' pixels are, for an output pixel and an inverse depth.
struct ViewSampler {
  const PreparedTriangle* p = nullptr;
  glm::mat3 to_rectified{1.0f};            // output pixel -> rectified novel pixel
  std::array<glm::mat3, 3> to_original{};  // H_k^-1
  std::array<glm::vec2, 3> shift{};
  std::array<float, 3> weight{};  // blend weights (floored)

  // View k's premultiplied RGBA where the point of output pixel (x, y) at inverse depth s is.
  void sample(int k, glm::vec2 q, float s, float c[4]) const {
    const glm::vec2 source = apply(to_original[k], q.x - shift[k].x * s, q.y - shift[k].y * s);
    sample_bilinear(p->originals[k], source.x, source.y, c);
  }
  glm::vec2 rectified(int x, int y) const { return apply(to_rectified, static_cast<float>(x), static_cast<float>(y)); }
  // Whether the views of more than half the weight show background where that point falls.
  bool shows_background(int x, int y, float s) const {
    const glm::vec2 q = rectified(x, y);
    float background = 0.0f, total = 0.0f;
    for (int k = 0; k < 3; ++k) {
      float c[4];
      sample(k, q, s, c);
      background += c[3] < kBackgroundAlpha ? weight[k] : 0.0f;
      total += weight[k];
    }
    return background > 0.5f * total;
  }
};

// Fills holes ring by ring with the mean of their known 8-neighbours (premultiplied RGBA), at
// the mean of their inverse depths (`surface` over `box`, 0 = none) - unless the views show
// background where that point would be (a gap between parts of the object, not a hole): then
// it stays transparent.
void fill_holes(const ViewSampler& views, const PixelBox& box, std::vector<float>& surface, Image& image,
                std::vector<uint8_t>& known, std::vector<int> holes) {
  const int w = image.width;
  struct Fill {
    int i;
    std::array<float, 4> c;
    float s;
  };
  std::vector<Fill> found;
  auto surface_at = [&](int x, int y) -> float& {
    return surface[size_t(y - box.y0) * box.width() + size_t(x - box.x0)];
  };
  while (!holes.empty()) {
    found.clear();
    size_t kept = 0;
    for (const int i : holes) {
      const int x = i % w, y = i / w;
      std::array<float, 4> sum{0, 0, 0, 0};
      float s = 0.0f;
      int n = 0, with_s = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < box.x0 || ny < box.y0 || nx > box.x1 || ny > box.y1 || !known[size_t(ny) * w + nx]) continue;
          const float* c = &image.rgba[(size_t(ny) * w + nx) * 4];
          for (int ch = 0; ch < 4; ++ch) sum[ch] += c[ch];
          ++n;
          if (surface_at(nx, ny) > 0.0f) s += surface_at(nx, ny), ++with_s;
        }
      if (n == 0 || with_s == 0) {
        holes[kept++] = i;
        continue;
      }
      s /= static_cast<float>(with_s);
      if (views.shows_background(x, y, s))
        sum = {0, 0, 0, 0};
      else
        for (float& v : sum) v /= static_cast<float>(n);
      found.push_back({i, sum, s});
    }
    if (found.empty()) break;  // unreachable from any sample: stays transparent
    holes.resize(kept);
    for (const Fill& f : found) {
      std::copy(f.c.begin(), f.c.end(), &image.rgba[size_t(f.i) * 4]);
      known[f.i] = 1;
      surface_at(f.i % w, f.i / w) = f.s;
    }
  }
}

// Blend (premultiplied, by weight) the samples within the tolerance of the nearest, and the
// views that see background there: a view with no sample at the pixel whose image is empty
// (alpha 0) where the nearest sample's point falls in it votes transparent. So a silhouette
// is the views' consensus, not the union of their errors; a view with neither (the point is
// hidden from it) is left out and the others renormalised. Sets `known` and `surface` (the
// nearest s) where a pixel has a sample.
template <typename Tiles>
void blend_views(const ViewSampler& views, const Tiles& tiles, const PixelBox& box, float tolerance, Image& image,
                 std::vector<uint8_t>& known, std::vector<float>& surface) {
  const int width = image.width;
  cv::parallel_for_(cv::Range(box.y0, box.y1 + 1), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y)
      for (int x = box.x0; x <= box.x1; ++x) {
        const size_t j = size_t(y) * width + x, t = size_t(y - box.y0) * box.width() + size_t(x - box.x0);
        float s[3];
        for (int k = 0; k < 3; ++k) {
          s[k] = 0.0f;
          for (const DepthTile& tile : tiles[k]) s[k] = std::max(s[k], tile.s[t]);
        }
        const float nearest = std::max({s[0], s[1], s[2]});
        if (!(nearest > 0.0f)) continue;
        const glm::vec2 q = views.rectified(x, y);
        float sum[4] = {0, 0, 0, 0}, total = 0.0f;  // total >= the nearest view's weight > 0
        for (int k = 0; k < 3; ++k) {
          const bool sampled = s[k] * tolerance >= nearest;
          if (!sampled && s[k] > 0.0f) continue;  // it sees a farther surface: the nearest is hidden from it
          float c[4];
          views.sample(k, q, sampled ? s[k] : nearest, c);
          if (!sampled && !(c[3] < kBackgroundAlpha)) continue;  // no vote: hidden from view k
          if (!sampled) c[0] = c[1] = c[2] = c[3] = 0.0f;
          for (int ch = 0; ch < 4; ++ch) sum[ch] += views.weight[k] * c[ch];
          total += views.weight[k];
        }
        for (int ch = 0; ch < 4; ++ch) image.rgba[j * 4 + ch] = sum[ch] / total;
        known[j] = 1;
        surface[t] = nearest;
      }
  });
}

}  // namespace

Image warp_to_novel_view(const PreparedTriangle& p, const NovelWarp& warp, const std::array<double, 3>& weights,
                         const MorphOptions& o) {
  const int width = warp.width, height = warp.height;
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.assign(size_t(width) * height * 4, 0.0f);
  std::array<ViewObject, 3> objects;
  cv::parallel_for_(cv::Range(0, 3), [&](const cv::Range& range) {
    for (int k = range.start; k < range.end; ++k) objects[k] = view_object(p, k, warp);
  });
  PixelBox box;  // the output's work region
  for (const ViewObject& v : objects) box.add(v.target);
  if (box.empty()) return image;
  // Each view's rows in kParts bands, rasterised in parallel into tiles of their own (merged
  // by the depth test in the blend), so two cores share three views evenly.
  constexpr int kParts = 2;
  std::array<std::array<DepthTile, kParts>, 3> tiles;
  cv::parallel_for_(cv::Range(0, 3 * kParts), [&](const cv::Range& range) {
    for (int task = range.start; task < range.end; ++task) {
      const ViewObject& v = objects[task / kParts];
      DepthTile& tile = tiles[task / kParts][task % kParts];
      tile.box = &box;
      tile.s.assign(size_t(box.width()) * box.height(), 0.0f);
      if (v.source.empty()) continue;
      const int rows = v.source.height(), part = task % kParts;
      warp_rows(v, rows * part / kParts, rows * (part + 1) / kParts, static_cast<float>(warp.magnification), tile);
    }
  });
  ViewSampler views;
  views.p = &p;
  views.to_rectified = to_float(glm::inverse(warp.derectification));
  for (int k = 0; k < 3; ++k) {
    views.to_original[k] = to_float(glm::inverse(p.rectification.homographies[k]));
    views.shift[k] = glm::vec2(warp.shifts[k]);
    views.weight[k] = std::max(static_cast<float>(weights[k]), kMinBlendWeight);
  }
  std::vector<uint8_t> known(size_t(width) * height, 0);
  std::vector<float> surface(size_t(box.width()) * box.height(), 0.0f);
  const float tolerance = static_cast<float>(1.0 + o.depth_tolerance);  // Z_k <= Z_nearest (1 + tol)
  blend_views(views, tiles, box, tolerance, image, known, surface);
  if (o.hole_size > 0) fill_holes(views, box, surface, image, known, find_holes(known, width, box, o.hole_size));
  return image;
}

}  // namespace pv