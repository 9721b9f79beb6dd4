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
  Box target;  // the output pixels its cells can reach (clipped to the output)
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
  // The object's box: where s is known (reading s is a quarter of reading RGBA), grown by the
  // border the dilation may reach.
  const Box region = search_region(p, k);
  for (int y = region.y0; y <= region.y1; ++y) {
    const float* row = &s_in[size_t(y) * canvas_width];
    int first = region.x0, last = region.x1;
    while (first <= last && !(row[first] > 0.0f)) ++first;
    while (last > first && !(row[last] > 0.0f)) --last;
    if (first <= last) o.source.add(first, y), o.source.add(last, y);
  }
  if (o.source.empty()) return o;
  o.source = {std::max(o.source.x0 - kDilationPasses, 0), std::max(o.source.y0 - kDilationPasses, 0),
              std::min(o.source.x1 + kDilationPasses, canvas_width - 1), std::min(o.source.y1 + kDilationPasses, view.height - 1)};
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
      const glm::vec2 at = glm::vec2(u.x, u.y) / u.z;
      if (!(u.z > 0.0f && std::abs(at.x) < 1e6f && std::abs(at.y) < 1e6f)) {
        o.s[i] = kNaN;  // behind the novel camera, or far outside the output
        continue;
      }
      o.at[i] = at;
      o.target.add(floor_int(at.x), floor_int(at.y));
      o.target.add(ceil_int(at.x), ceil_int(at.y));
    }
  o.target = {std::max(o.target.x0, 0), std::max(o.target.y0, 0), std::min(o.target.x1, warp.width - 1),
              std::min(o.target.y1, warp.height - 1)};
  return o;
}

// Part of one view forward-warped: inverse depth over the work box of the output (0 = none).
struct DepthTile {
  const Box* box = nullptr;
  std::vector<float> s;
  void write(int x, int y, float value) {
    if (x < box->x0 || y < box->y0 || x > box->x1 || y > box->y1) return;
    float& target = s[size_t(y - box->y0) * box->width() + size_t(x - box->x0)];
    if (value > target) target = value;
  }
};

// A triangle's barycentric set-up: the weights of a and b at p are u . (x, y, 1) and
// v . (x, y, 1); the third is 1 - both.
struct Barycentric {
  glm::vec3 u{0.0f}, v{0.0f};
  bool valid = false;
};

inline Barycentric barycentric(glm::vec2 a, glm::vec2 b, glm::vec2 c) {
  const float area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
  Barycentric t;
  if (std::abs(area) < 1e-8f) return t;
  const float inv = 1.0f / area;
  t.u = glm::vec3(b.y - c.y, c.x - b.x, b.x * c.y - c.x * b.y) * inv;
  t.v = glm::vec3(c.y - a.y, a.x - c.x, c.x * a.y - a.x * c.y) * inv;
  t.valid = true;
  return t;
}

// Rasterises a warped 2x2 cell (corners q00, q10, q01, q11 with their s) as the triangles
// (00, 10, 11) and (00, 11, 01): pixel centres inside, edges included (a shared edge's pixels
// go to both; the depth test keeps the larger).
void raster_cell(DepthTile& d, glm::vec2 lo, glm::vec2 hi, const glm::vec2 q[4], const float s[4]) {
  const int x0 = std::max(d.box->x0, ceil_int(lo.x)), x1 = std::min(d.box->x1, floor_int(hi.x));
  const int y0 = std::max(d.box->y0, ceil_int(lo.y)), y1 = std::min(d.box->y1, floor_int(hi.y));
  if (x0 > x1 || y0 > y1) return;  // holds no pixel centre
  const Barycentric first = barycentric(q[0], q[1], q[3]);
  Barycentric second;
  bool second_ready = false;
  constexpr float kEdge = -1e-5f;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const glm::vec3 p(static_cast<float>(x), static_cast<float>(y), 1.0f);
      if (first.valid) {
        const float u = glm::dot(first.u, p), v = glm::dot(first.v, p), w = 1.0f - u - v;
        if (u >= kEdge && v >= kEdge && w >= kEdge) {
          d.write(x, y, u * s[0] + v * s[1] + w * s[3]);
          continue;
        }
      }
      if (!second_ready) second = barycentric(q[0], q[3], q[2]), second_ready = true;
      if (!second.valid) continue;
      const float u = glm::dot(second.u, p), v = glm::dot(second.v, p), w = 1.0f - u - v;
      if (u >= kEdge && v >= kEdge && w >= kEdge) d.write(x, y, u * s[0] + v * s[3] + w * s[2]);
    }
}

// Source rows [row_begin, row_end) of view `o` forward-warped into `d`: every 2x2 cell of
// object pixels whose top row is there, as two triangles, unless it spans a depth edge; pixels
// of those rows in no such cell splat to their nearest output pixel. (A pixel of the first row
// may be in a cell of the rows before: splatting it too changes nothing, the test keeps the max.)
void warp_rows(const ViewObject& o, int row_begin, int row_end, float max_span, DepthTile& d) {
  const int w = o.source.width(), h = o.source.height();
  std::vector<uint8_t> in_cell(size_t(row_end - row_begin + 1) * w, 0);
  for (int y = row_begin; y < row_end && y + 1 < h; ++y)
    for (int x = 0; x + 1 < w; ++x) {
      const size_t i = size_t(y) * w + x;
      const float s00 = o.s[i], s10 = o.s[i + 1], s01 = o.s[i + w], s11 = o.s[i + w + 1];
      if (!(s00 > 0.0f && s10 > 0.0f && s01 > 0.0f && s11 > 0.0f)) continue;
      const glm::vec2 q[4] = {o.at[i], o.at[i + 1], o.at[i + w], o.at[i + w + 1]};
      const glm::vec2 lo = glm::min(glm::min(q[0], q[1]), glm::min(q[2], q[3]));
      const glm::vec2 hi = glm::max(glm::max(q[0], q[1]), glm::max(q[2], q[3]));
      if (hi.x - lo.x > max_span || hi.y - lo.y > max_span) continue;
      const size_t c = size_t(y - row_begin) * w + x;
      in_cell[c] = in_cell[c + 1] = in_cell[c + w] = in_cell[c + w + 1] = 1;
      const float corner_s[4] = {s00, s10, s01, s11};
      raster_cell(d, lo, hi, q, corner_s);
    }
  for (int y = row_begin; y < row_end; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y) * w + x;
      if (in_cell[size_t(y - row_begin) * w + x] || !(o.s[i] > 0.0f)) continue;
      d.write(floor_int(o.at[i].x + 0.5f), floor_int(o.at[i].y + 0.5f), o.s[i]);
    }
}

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

// Where the three views' pixels are, for an output pixel and an inverse depth.
struct ViewSampler {
  const PreparedTriangle* p = nullptr;
  glm::mat3 to_rectified{1.0f};           // output pixel -> rectified novel pixel
  std::array<glm::mat3, 3> to_original{};  // H_k^-1
  std::array<glm::vec2, 3> shift{};
  std::array<float, 3> weight{};           // blend weights (floored)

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
void fill_holes(const ViewSampler& views, const Box& box, std::vector<float>& surface, Image& image,
                std::vector<uint8_t>& known, std::vector<int> holes) {
  const int w = image.width, h = image.height;
  struct Fill {
    int i;
    std::array<float, 4> c;
    float s;
  };
  std::vector<Fill> found;
  auto surface_at = [&](int x, int y) -> float& { return surface[size_t(y - box.y0) * box.width() + size_t(x - box.x0)]; };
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
      if (views.shows_background(x, y, s)) sum = {0, 0, 0, 0};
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
  (void)h;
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
  Box box;  // the output's work region
  for (const ViewObject& v : objects) box.add(v.target);
  if (box.empty()) return image;
  // Each view's rows in kParts bands, rasterised in parallel into tiles of their own (merged
  // by the depth test in the blend), so two cores share three views evenly.
  constexpr int kParts = 2;
  std::array<std::array<DepthTile, kParts>, 3> tiles;
  const float max_span = kMaxCellStretch * std::max(1.0f, static_cast<float>(warp.magnification));
  cv::parallel_for_(cv::Range(0, 3 * kParts), [&](const cv::Range& range) {
    for (int task = range.start; task < range.end; ++task) {
      const ViewObject& v = objects[task / kParts];
      DepthTile& tile = tiles[task / kParts][task % kParts];
      tile.box = &box;
      tile.s.assign(size_t(box.width()) * box.height(), 0.0f);
      if (v.source.empty()) continue;
      const int rows = v.source.height(), part = task % kParts;
      warp_rows(v, rows * part / kParts, rows * (part + 1) / kParts, max_span, tile);
    }
  });
  std::vector<uint8_t> known(size_t(width) * height, 0);

  // Blend (premultiplied, by weight) the samples within the tolerance of the nearest, and the
  // views that see background there: a view with no sample at the pixel whose image is empty
  // (alpha 0) where the nearest sample's point falls in it votes transparent. So a silhouette
  // is the views' consensus, not the union of their errors; a view with neither (the point is
  // hidden from it) is left out and the others renormalised.
  const float tolerance = static_cast<float>(1.0 + o.depth_tolerance);  // Z_k <= Z_nearest (1 + tol)
  ViewSampler views;
  views.p = &p;
  views.to_rectified = to_float(glm::inverse(warp.derectification));
  for (int k = 0; k < 3; ++k) {
    views.to_original[k] = to_float(glm::inverse(p.rectification.homographies[k]));
    views.shift[k] = glm::vec2(warp.shifts[k]);
    views.weight[k] = std::max(static_cast<float>(weights[k]), kMinBlendWeight);
  }
  std::vector<float> surface(size_t(box.width()) * box.height(), 0.0f);  // the nearest s per pixel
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
        float sum[4] = {0, 0, 0, 0}, total = 0.0f;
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
  if (o.hole_size > 0) fill_holes(views, box, surface, image, known, find_holes(known, width, box, o.hole_size));
  return image;
}

}  // namespace pv
