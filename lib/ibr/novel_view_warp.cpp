// The warp and blend of the morph (novel_view_warp.h). Per view: its object's inverse depths
// (the silhouette's partial-alpha border given its neighbours'), placed in the output and
// rasterised as a mesh of the pixel grid (two triangles per 2x2 pixels, s interpolated, larger s
// wins), so stretched surfaces get no cracks and farther ones do not show through. The warp
// depends on s alone, so an output pixel's s says where its colour is in the view: the colour
// is sampled once from the original image. Then the three blend by weight; small holes fill.
#include "ibr/novel_view_warp.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <opencv2/core.hpp>

namespace pv {
namespace {

// Blend weight floor: a view of weight 0 (a direction on the triangle's edge) still fills
// pixels no other view sees, but is negligible wherever another view has a sample.
constexpr float kMinBlendWeight = 1e-3f;
// A view's image below this alpha where a sample's point falls in it shows background there.
constexpr float kBackgroundAlpha = 1.0f / 255.0f;
// Passes of the silhouette dilation: object pixels (alpha > 0) without an inverse depth take
// their neighbours' within this many pixels; farther ones are not warped.
constexpr int kDilationPasses = 4;
// A 2x2 cell of pixels whose warp spans more than this many times its size unwarped (in x or y)
// is not a surface stretched but a depth edge opening (a disocclusion): no rubber sheet there.
constexpr float kMaxCellStretch = 3.0f;

struct Box {
  int x0 = INT_MAX, y0 = INT_MAX, x1 = INT_MIN, y1 = INT_MIN;  // inclusive
  void add(int x, int y) {
    x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
  }
  void add(const Box& b) {
    if (!b.empty()) add(b.x0, b.y0), add(b.x1, b.y1);
  }
  bool empty() const { return x1 < x0; }
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
};

glm::mat3 to_float(const glm::dmat3& m) { return glm::mat3(m); }

inline glm::vec2 apply(const glm::mat3& H, float x, float y) {
  const glm::vec3 q = H * glm::vec3(x, y, 1.0f);
  return glm::vec2(q.x, q.y) / q.z;
}

// The canvas region that can hold view k's object: the bounding box of its original image's
// warped corners (the rest of the rectified image is empty by construction).
Box search_region(const PreparedTriangle& p, int k) {
  const Rectification& r = p.rectification;
  const Box canvas{0, 0, r.width - 1, r.height - 1};
  const Image& original = p.originals[k];
  Box box;
  for (const glm::dvec2 c : {glm::dvec2(-1, -1), glm::dvec2(original.width, -1), glm::dvec2(-1, original.height),
                             glm::dvec2(original.width, original.height)}) {
    const glm::dvec3 q = r.homographies[k] * glm::dvec3(c, 1.0);
    if (!(q.z > 0.0)) return canvas;
    box.add(static_cast<int>(std::floor(q.x / q.z)), static_cast<int>(std::floor(q.y / q.z)));
    box.add(static_cast<int>(std::ceil(q.x / q.z)), static_cast<int>(std::ceil(q.y / q.z)));
  }
  return {std::max(box.x0, 0), std::max(box.y0, 0), std::min(box.x1, canvas.x1), std::min(box.y1, canvas.y1)};
}

// One rectified view's object: s over `source` (canvas pixels; NaN = not warped) and where
// each of those pixels lands in the output.
struct ViewObject {
  Box source;
  std::vector<float> s;
  std::vector<glm::vec2> at;
};

// The silhouette's partial-alpha border (alpha > 0, s NaN) takes the largest s of its valid
// 8-neighbours, pass by pass, so it moves with the object.
void dilate_border(int w, int h, std::vector<int> pending, std::vector<float>& s) {
  std::vector<std::pair<int, float>> found;
  for (int pass = 0; pass < kDilationPasses && !pending.empty(); ++pass) {
    found.clear();
    size_t kept = 0;
    for (const int i : pending) {
      const int x = i % w, y = i / w;
      float best = std::numeric_limits<float>::infinity();
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const float v = s[size_t(ny) * w + nx];
          if (v > 0.0f) best = std::min(best, v);
        }
      if (best < std::numeric_limits<float>::infinity()) found.push_back({i, best});
      else pending[kept++] = i;
    }
    pending.resize(kept);
    for (const auto& [i, v] : found) s[i] = v;
  }
}

ViewObject view_object(const PreparedTriangle& p, int k, const NovelWarp& warp) {
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  const Image& view = p.rectified[k];
  const std::vector<float>& s_in = p.inverse_depth[k];
  const int canvas_width = view.width;
  ViewObject o;
  const Box region = search_region(p, k);
  for (int y = region.y0; y <= region.y1; ++y)
    for (int x = region.x0; x <= region.x1; ++x)
      if (view.rgba[(size_t(y) * canvas_width + x) * 4 + 3] > 0.0f) o.source.add(x, y);
  if (o.source.empty()) return o;
  const int w = o.source.width(), h = o.source.height();
  o.s.assign(size_t(w) * h, kNaN);
  std::vector<int> pending;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(o.source.y0 + y) * canvas_width + size_t(o.source.x0 + x);
      if (!(view.rgba[i * 4 + 3] > 0.0f)) continue;
      const float s = s_in[i];
      if (s > 0.0f && s < std::numeric_limits<float>::infinity()) o.s[size_t(y) * w + x] = s;
      else pending.push_back(y * w + x);
    }
  dilate_border(w, h, std::move(pending), o.s);
  const glm::mat3 D = to_float(warp.derectification);
  const glm::vec2 shift(warp.shifts[k]);
  o.at.resize(o.s.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y) * w + x;
      const float s = o.s[i];
      if (!(s > 0.0f)) continue;
      const glm::vec3 u = D * glm::vec3(static_cast<float>(o.source.x0 + x) + shift.x * s,
                                        static_cast<float>(o.source.y0 + y) + shift.y * s, 1.0f);
      if (u.z > 0.0f) o.at[i] = glm::vec2(u.x, u.y) / u.z;
      else o.s[i] = kNaN;  // behind the novel camera
    }
  return o;
}

// One view's inverse depth in the output (0 = no sample) and the box of the pixels written.
struct WarpedDepth {
  std::vector<float> s;
  Box box;
};

inline void write_nearest(int width, WarpedDepth& d, int x, int y, float s) {
  float& target = d.s[size_t(y) * width + x];
  if (s > target) target = s;
  d.box.add(x, y);
}

// Rasterises triangle (a, b, c) with its corners' s: pixel centres inside, edges included (a
// shared edge's pixels go to both triangles; the depth test keeps the larger).
void raster_triangle(int width, int height, WarpedDepth& d, glm::vec2 a, glm::vec2 b, glm::vec2 c, float sa, float sb,
                     float sc) {
  const float area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
  if (std::abs(area) < 1e-8f) return;
  const float inv = 1.0f / area;
  const int x0 = std::max(0, static_cast<int>(std::ceil(std::min({a.x, b.x, c.x}))));
  const int x1 = std::min(width - 1, static_cast<int>(std::floor(std::max({a.x, b.x, c.x}))));
  const int y0 = std::max(0, static_cast<int>(std::ceil(std::min({a.y, b.y, c.y}))));
  const int y1 = std::min(height - 1, static_cast<int>(std::floor(std::max({a.y, b.y, c.y}))));
  constexpr float kEdge = -1e-5f;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const float px = static_cast<float>(x), py = static_cast<float>(y);
      const float u = ((b.x - px) * (c.y - py) - (c.x - px) * (b.y - py)) * inv;  // weight of a
      const float v = ((c.x - px) * (a.y - py) - (a.x - px) * (c.y - py)) * inv;  // weight of b
      const float t = 1.0f - u - v;
      if (u < kEdge || v < kEdge || t < kEdge) continue;
      write_nearest(width, d, x, y, u * sa + v * sb + t * sc);
    }
}

// View `o` forward-warped into the output: every 2x2 cell of object pixels as two triangles
// unless it spans a depth edge; pixels in no such cell splat to their nearest output pixel.
WarpedDepth warp_inverse_depth(const ViewObject& o, int width, int height, float magnification) {
  const float max_span = kMaxCellStretch * std::max(1.0f, magnification);
  WarpedDepth d;
  d.s.assign(size_t(width) * height, 0.0f);
  if (o.source.empty()) return d;
  const int w = o.source.width(), h = o.source.height();
  std::vector<uint8_t> in_cell(o.s.size(), 0);
  for (int y = 0; y + 1 < h; ++y)
    for (int x = 0; x + 1 < w; ++x) {
      const size_t i = size_t(y) * w + x;
      const float s00 = o.s[i], s10 = o.s[i + 1], s01 = o.s[i + w], s11 = o.s[i + w + 1];
      if (!(s00 > 0.0f && s10 > 0.0f && s01 > 0.0f && s11 > 0.0f)) continue;
      const glm::vec2 q00 = o.at[i], q10 = o.at[i + 1], q01 = o.at[i + w], q11 = o.at[i + w + 1];
      const glm::vec2 lo = glm::min(glm::min(q00, q10), glm::min(q01, q11));
      const glm::vec2 hi = glm::max(glm::max(q00, q10), glm::max(q01, q11));
      if (hi.x - lo.x > max_span || hi.y - lo.y > max_span) continue;
      in_cell[i] = in_cell[i + 1] = in_cell[i + w] = in_cell[i + w + 1] = 1;
      if (std::ceil(lo.x) > hi.x || std::ceil(lo.y) > hi.y) continue;  // holds no pixel centre
      raster_triangle(width, height, d, q00, q10, q11, s00, s10, s11);
      raster_triangle(width, height, d, q00, q11, q01, s00, s11, s01);
    }
  for (size_t i = 0; i < o.s.size(); ++i) {
    if (in_cell[i] || !(o.s[i] > 0.0f)) continue;
    const int x = static_cast<int>(std::floor(o.at[i].x + 0.5f)), y = static_cast<int>(std::floor(o.at[i].y + 0.5f));
    if (x >= 0 && y >= 0 && x < width && y < height) write_nearest(width, d, x, y, o.s[i]);
  }
  return d;
}

// Bilinear premultiplied RGBA at (x, y); transparent outside the image.
inline void sample_bilinear(const Image& image, float x, float y, float out[4]) {
  const float fx = std::floor(x), fy = std::floor(y);
  const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
  const float ax = x - fx, ay = y - fy;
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
std::vector<int> find_holes(const std::vector<uint8_t>& known, int width, const Box& box, int size) {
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

// Fills holes ring by ring with the mean of their known 8-neighbours (premultiplied RGBA).
void fill_holes(Image& image, std::vector<uint8_t>& known, std::vector<int> holes) {
  const int w = image.width, h = image.height;
  std::vector<std::pair<int, std::array<float, 4>>> found;
  while (!holes.empty()) {
    found.clear();
    size_t kept = 0;
    for (const int i : holes) {
      const int x = i % w, y = i / w;
      std::array<float, 4> sum{0, 0, 0, 0};
      int n = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h || !known[size_t(ny) * w + nx]) continue;
          const float* c = &image.rgba[(size_t(ny) * w + nx) * 4];
          for (int ch = 0; ch < 4; ++ch) sum[ch] += c[ch];
          ++n;
        }
      if (n == 0) {
        holes[kept++] = i;
        continue;
      }
      for (float& v : sum) v /= static_cast<float>(n);
      found.push_back({i, sum});
    }
    if (found.empty()) break;  // unreachable from any sample: stays transparent
    holes.resize(kept);
    for (const auto& [i, c] : found) {
      std::copy(c.begin(), c.end(), &image.rgba[size_t(i) * 4]);
      known[i] = 1;
    }
  }
}

}  // namespace

Image warp_to_novel_view(const PreparedTriangle& p, const NovelWarp& warp, const std::array<double, 3>& weights,
                         const MorphOptions& o) {
  const int width = warp.width, height = warp.height;
  std::array<WarpedDepth, 3> depth;
  cv::parallel_for_(cv::Range(0, 3), [&](const cv::Range& range) {
    for (int k = range.start; k < range.end; ++k) depth[k] = warp_inverse_depth(view_object(p, k, warp), width, height, static_cast<float>(warp.magnification));
  });
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.assign(size_t(width) * height * 4, 0.0f);
  Box box;
  for (const WarpedDepth& d : depth) box.add(d.box);
  if (box.empty()) return image;
  std::vector<uint8_t> known(size_t(width) * height, 0);

  // Blend (premultiplied, by weight) the samples within the tolerance of the nearest, and the
  // views that see background there: a view with no sample at the pixel whose image is empty
  // (alpha 0) where the nearest sample's point falls in it votes transparent. So a silhouette
  // is the views' consensus, not the union of their errors; a view with neither (the point is
  // hidden from it) is left out and the others renormalised.
  const float tolerance = static_cast<float>(1.0 + o.depth_tolerance);  // Z_k <= Z_nearest (1 + tol)
  const glm::mat3 to_rectified = to_float(glm::inverse(warp.derectification));
  std::array<glm::mat3, 3> to_original;
  std::array<glm::vec2, 3> shift;
  std::array<float, 3> blend_weight;
  for (int k = 0; k < 3; ++k) {
    to_original[k] = to_float(glm::inverse(p.rectification.homographies[k]));
    shift[k] = glm::vec2(warp.shifts[k]);
    blend_weight[k] = std::max(static_cast<float>(weights[k]), kMinBlendWeight);
  }
  cv::parallel_for_(cv::Range(box.y0, box.y1 + 1), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y)
      for (int x = box.x0; x <= box.x1; ++x) {
        const size_t j = size_t(y) * width + x;
        const float s[3] = {depth[0].s[j], depth[1].s[j], depth[2].s[j]};
        const float nearest = std::max({s[0], s[1], s[2]});
        if (!(nearest > 0.0f)) continue;
        const glm::vec2 q = apply(to_rectified, static_cast<float>(x), static_cast<float>(y));
        float sum[4] = {0, 0, 0, 0}, total = 0.0f;
        for (int k = 0; k < 3; ++k) {
          const bool sampled = s[k] * tolerance >= nearest;
          if (!sampled && s[k] > 0.0f) continue;  // it sees a farther surface: the nearest is hidden from it
          const float sk = sampled ? s[k] : nearest;
          const glm::vec2 source = apply(to_original[k], q.x - shift[k].x * sk, q.y - shift[k].y * sk);
          float c[4];
          sample_bilinear(p.originals[k], source.x, source.y, c);
          if (!sampled && !(c[3] < kBackgroundAlpha)) continue;  // no vote: hidden from view k
          if (!sampled) c[0] = c[1] = c[2] = c[3] = 0.0f;
          for (int ch = 0; ch < 4; ++ch) sum[ch] += blend_weight[k] * c[ch];
          total += blend_weight[k];
        }
        for (int ch = 0; ch < 4; ++ch) image.rgba[j * 4 + ch] = sum[ch] / total;
        known[j] = 1;
      }
  });
  if (o.hole_size > 0) fill_holes(image, known, find_holes(known, width, box, o.hole_size));
  return image;
}

}  // namespace pv
