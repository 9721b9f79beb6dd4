// One view's pixel grid forward-warped as a mesh (view_mesh_warp.h).
#include "ibr/view_mesh_warp.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pv {
namespace {

// Passes of the silhouette dilation: object pixels (alpha > 0) without an inverse depth take
// their neighbours' within this many pixels; farther ones are not warped.
constexpr int kDilationPasses = 4;
// A 2x2 cell of pixels whose warp spans more than this many times its size unwarped (in x or y)
// is not a surface stretched but a depth edge opening (a disocclusion): no rubber sheet there.
constexpr float kMaxCellStretch = 3.0f;

glm::mat3 to_float(const glm::dmat3& m) { return glm::mat3(m); }

// The canvas region that can hold view k's object: the bounding box of its original image's
// warped corners (the rest of the rectified image is empty by construction).
PixelBox search_region(const PreparedTriangle& p, int k) {
  const Rectification& r = p.rectification;
  const PixelBox canvas{0, 0, r.width - 1, r.height - 1};
  const Image& original = p.originals[k];
  PixelBox box;
  for (const glm::dvec2 c : {glm::dvec2(-1, -1), glm::dvec2(original.width, -1), glm::dvec2(-1, original.height),
                             glm::dvec2(original.width, original.height)}) {
    const glm::dvec3 q = r.homographies[k] * glm::dvec3(c, 1.0);
    if (!(q.z > 0.0)) return canvas;
    box.add(static_cast<int>(std::floor(q.x / q.z)), static_cast<int>(std::floor(q.y / q.z)));
    box.add(static_cast<int>(std::ceil(q.x / q.z)), static_cast<int>(std::ceil(q.y / q.z)));
  }
  return {std::max(box.x0, 0), std::max(box.y0, 0), std::min(box.x1, canvas.x1), std::min(box.y1, canvas.y1)};
}

// The silhouette's partial-alpha border (alpha > 0, s NaN) takes the smallest s (the farthest)
// of its valid 8-neighbours, pass by pass, so it moves with the object: at a curved object's
// contour the depth grows fastest towards the border, and the nearest neighbour's would move
// the border too far (measured: 1.5 dB less against the truth on the knotted mug).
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
      if (best < std::numeric_limits<float>::infinity())
        found.push_back({i, best});
      else
        pending[kept++] = i;
    }
    pending.resize(kept);
    for (const auto& [i, v] : found) s[i] = v;
  }
}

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

}  // namespace

ViewObject view_object(const PreparedTriangle& p, int k, const NovelWarp& warp) {
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  const Image& view = p.rectified[k];
  const std::vector<float>& s_in = p.inverse_depth[k];
  const int canvas_width = view.width;
  ViewObject o;
  // The object's box: where s is known (reading s is a quarter of reading RGBA), grown by the
  // border the dilation may reach.
  const PixelBox region = search_region(p, k);
  for (int y = region.y0; y <= region.y1; ++y) {
    const float* row = &s_in[size_t(y) * canvas_width];
    int first = region.x0, last = region.x1;
    while (first <= last && !(row[first] > 0.0f)) ++first;
    while (last > first && !(row[last] > 0.0f)) --last;
    if (first <= last) o.source.add(first, y), o.source.add(last, y);
  }
  if (o.source.empty()) return o;
  o.source = {std::max(o.source.x0 - kDilationPasses, 0), std::max(o.source.y0 - kDilationPasses, 0),
              std::min(o.source.x1 + kDilationPasses, canvas_width - 1),
              std::min(o.source.y1 + kDilationPasses, view.height - 1)};
  const int w = o.source.width(), h = o.source.height();
  o.s.assign(size_t(w) * h, kNaN);
  std::vector<int> pending;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(o.source.y0 + y) * canvas_width + size_t(o.source.x0 + x);
      if (!(view.rgba[i * 4 + 3] > 0.0f)) continue;
      const float s = s_in[i];
      if (s > 0.0f && s < std::numeric_limits<float>::infinity())
        o.s[size_t(y) * w + x] = s;
      else
        pending.push_back(y * w + x);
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

void warp_rows(const ViewObject& o, int row_begin, int row_end, float magnification, DepthTile& d) {
  const float max_span = kMaxCellStretch * std::max(1.0f, magnification);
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

}  // namespace pv
