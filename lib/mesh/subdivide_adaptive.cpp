// Adaptive subdivision: split only the edges whose straight image under a non-linear projection
// strays from the image of the edge itself (tested at the midpoint), until it is within tolerance.
// Edges are told apart by position, not index, so that seams of repeated vertices (make_box's
// corners, UV seams) are refined alike on both sides and never open.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <utility>

#include "mesh/edge_midpoint.h"
#include "mesh/mesh.h"

namespace pv {
namespace {

using ToPixels = std::function<glm::vec2(const glm::vec3&)>;
constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();

uint64_t pair_key(uint32_t a, uint32_t b) { return a < b ? (uint64_t{a} << 32) | b : (uint64_t{b} << 32) | a; }

// Ids for 64-bit keys (the index pairs of split edges), by open addressing: std::unordered_map
// allocates a node per entry.
class KeyIds {
 public:
  explicit KeyIds(size_t expected) {
    size_t capacity = 16;
    while (capacity < 2 * expected) capacity <<= 1;
    slots_.assign(capacity, {kEmpty, 0});
    mask_ = capacity - 1;
  }
  // The id of `key`, which becomes `next` (and `added` true) when the key is new.
  uint32_t find_or_add(uint64_t key, uint32_t next, bool& added) {
    for (size_t i = (key * 0x9E3779B97F4A7C15ull) >> 20 & mask_;; i = (i + 1) & mask_) {
      added = slots_[i].key == kEmpty;
      if (added) slots_[i] = {key, next};
      if (added || slots_[i].key == key) return slots_[i].id;
    }
  }

 private:
  static constexpr uint64_t kEmpty = ~uint64_t{0};  // no pair of ids below kNone makes it
  struct Slot {
    uint64_t key;
    uint32_t id;
  };
  std::vector<Slot> slots_;
  size_t mask_ = 0;
};

// The mesh being refined, with each vertex's projection and its place id: vertices at equal
// positions share a place id (only edge decisions use it; connectivity stays the file's).
struct Refining {
  Mesh mesh;
  std::vector<glm::vec2> px;
  std::vector<uint32_t> place;
  uint32_t place_count = 0;
};

// Places by sorting the vertices on their position's bits (+ 0.0f makes -0 into +0, so that
// equal positions have equal bits); faster than hashing 437k positions.
void assign_places(Refining& r) {
  const size_t n = r.mesh.positions.size();
  std::vector<std::array<uint32_t, 3>> bits(n);
  for (size_t v = 0; v < n; ++v) {
    const glm::vec3 p = r.mesh.positions[v] + glm::vec3(0.0f);
    std::memcpy(bits[v].data(), &p, sizeof p);
  }
  std::vector<uint32_t> order(n);
  for (size_t v = 0; v < n; ++v) order[v] = static_cast<uint32_t>(v);
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return bits[a] < bits[b]; });
  r.place.assign(n, 0);
  for (size_t i = 0; i < n; ++i) {
    if (i > 0 && bits[order[i]] != bits[order[i - 1]]) ++r.place_count;
    r.place[order[i]] = r.place_count;
  }
  if (n > 0) ++r.place_count;
}

// The edges between places: of_corner[3t + k] is the edge from corner k to corner k + 1 of
// triangle t, ends[e] one index pair of edge e (any: its twins lie at the same positions), and
// the triangles on edge e are on[first[e]] .. on[first[e + 1] - 1].
struct EdgeTable {
  std::vector<uint32_t> of_corner, first, on;
  std::vector<std::array<uint32_t, 2>> ends;
};

// Edges found by bucketing corners on their lower place and searching the few edges of that
// place: cache-friendly, where a hash table of 1.3M edges (the full dragon) cost most of a pass.
EdgeTable build_edges(const Refining& r) {
  const std::vector<uint32_t>& idx = r.mesh.indices;
  auto ends_of = [&](size_t c) {
    const uint32_t a = r.place[idx[c]], b = r.place[idx[c - c % 3 + (c + 1) % 3]];
    return std::pair{std::min(a, b), std::max(a, b)};
  };
  std::vector<uint32_t> start(size_t{r.place_count} + 1, 0);
  for (size_t c = 0; c < idx.size(); ++c) ++start[ends_of(c).first + 1];
  for (size_t p = 0; p < r.place_count; ++p) start[p + 1] += start[p];
  std::vector<uint32_t> filled(start.begin(), start.end() - 1), bucket_hi(idx.size()), bucket_edge(idx.size());
  EdgeTable table;
  table.of_corner.resize(idx.size());
  for (size_t c = 0; c < idx.size(); ++c) {
    const auto [lo, hi] = ends_of(c);
    uint32_t i = start[lo];
    while (i < filled[lo] && bucket_hi[i] != hi) ++i;
    if (i == filled[lo]) {  // a new edge
      bucket_hi[i] = hi;
      bucket_edge[i] = static_cast<uint32_t>(table.ends.size());
      ++filled[lo];
      table.ends.push_back({idx[c], idx[c - c % 3 + (c + 1) % 3]});
    }
    table.of_corner[c] = bucket_edge[i];
  }
  table.first.assign(table.ends.size() + 1, 0);  // triangles per edge, as offsets
  for (uint32_t e : table.of_corner) ++table.first[e + 1];
  for (size_t e = 0; e < table.ends.size(); ++e) table.first[e + 1] += table.first[e];
  table.on.resize(idx.size());
  std::vector<uint32_t> fill(table.first.begin(), table.first.end() - 1);
  for (size_t c = 0; c < idx.size(); ++c) table.on[fill[table.of_corner[c]]++] = static_cast<uint32_t>(c / 3);
  return table;
}

bool finite(const glm::vec2& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// Per edge: whether it may split (distinct places, finite projections at both ends and the
// midpoint), whether its chord error exceeds the tolerance, and its midpoint's projection.
struct Marks {
  std::vector<uint8_t> splittable, marked;
  std::vector<glm::vec2> mid_px;
};

Marks mark_edges(const Refining& r, const EdgeTable& edges, const ToPixels& to_pixels, float tolerance) {
  Marks m{std::vector<uint8_t>(edges.ends.size(), 0), std::vector<uint8_t>(edges.ends.size(), 0),
          std::vector<glm::vec2>(edges.ends.size(), glm::vec2(0.0f))};
  for (size_t e = 0; e < edges.ends.size(); ++e) {
    const auto [a, b] = edges.ends[e];
    if (r.place[a] == r.place[b] || !finite(r.px[a]) || !finite(r.px[b])) continue;
    // The expression of append_edge_midpoint, so that the projection tested is the new vertex's.
    m.mid_px[e] = to_pixels(0.5f * (r.mesh.positions[a] + r.mesh.positions[b]));
    if (!finite(m.mid_px[e])) continue;
    m.splittable[e] = 1;
    // The rasteriser draws the chord between the projected ends; the edge's image passes
    // through the projected midpoint.
    m.marked[e] = glm::length(m.mid_px[e] - 0.5f * (r.px[a] + r.px[b])) > tolerance;
  }
  return m;
}

// The corner k (edge from corner k to k + 1) of triangle t with the longest edge in object
// space among the corners in `mask` (bit k), the first of equals.
size_t longest_corner(const Mesh& mesh, size_t t, unsigned mask) {
  size_t best = 3;
  float best_len = -1.0f;
  for (size_t k = 0; k < 3; ++k) {
    if (!(mask & (1u << k))) continue;
    const glm::vec3 d = mesh.positions[mesh.indices[3 * t + k]] - mesh.positions[mesh.indices[3 * t + (k + 1) % 3]];
    if (glm::dot(d, d) > best_len) best = k, best_len = glm::dot(d, d);
  }
  return best;
}

// Closure (Rivara's longest-edge refinement): a triangle with a marked edge also splits its
// longest edge, when that may split. Without it a long edge that happens to pass the midpoint
// test is never split, and bisecting its neighbours makes slivers whose new edges fail the test
// again at every pass (a chord error that stops shrinking). Marks only grow: this terminates.
void close_marks(const Mesh& mesh, const EdgeTable& edges, Marks& m) {
  std::vector<uint32_t> work;
  for (size_t e = 0; e < m.marked.size(); ++e)
    if (m.marked[e]) work.push_back(static_cast<uint32_t>(e));
  while (!work.empty()) {
    const uint32_t e = work.back();
    work.pop_back();
    for (uint32_t i = edges.first[e]; i < edges.first[e + 1]; ++i) {
      const size_t t = edges.on[i];
      const uint32_t longest = edges.of_corner[3 * t + longest_corner(mesh, t, 7u)];
      if (m.marked[longest] || !m.splittable[longest]) continue;
      m.marked[longest] = 1;
      work.push_back(longest);
    }
  }
}

// The children of triangle v whose edge k (v[k] to v[k+1]) has midpoint m[k] (kNone when not
// split), with the parent's winding. One or two split edges: bisect the longest split edge
// from its midpoint to the opposite corner, then the other, if any, in its half. Three: the
// four similar triangles of subdivide_uniform.
void split_triangle(const Mesh& mesh, size_t t, const std::array<uint32_t, 3>& m, std::vector<uint32_t>& out) {
  const uint32_t* v = &mesh.indices[3 * t];
  const unsigned mask = (m[0] != kNone) | (m[1] != kNone) << 1 | (m[2] != kNone) << 2;
  if (mask == 0) {
    out.insert(out.end(), {v[0], v[1], v[2]});
    return;
  }
  if (mask == 7u) {
    out.insert(out.end(), {v[0], m[0], m[2], m[0], v[1], m[1], m[2], m[1], v[2], m[0], m[1], m[2]});
    return;
  }
  // Rotate so that the edge bisected first is (a, b), with midpoint ab and c opposite.
  const size_t r = longest_corner(mesh, t, mask);
  const uint32_t a = v[r], b = v[(r + 1) % 3], c = v[(r + 2) % 3], ab = m[r], bc = m[(r + 1) % 3], ca = m[(r + 2) % 3];
  if (bc != kNone)
    out.insert(out.end(), {a, ab, c, ab, b, bc, ab, bc, c});  // (ab, b, c) bisected at bc
  else if (ca != kNone)
    out.insert(out.end(), {ab, b, c, c, ca, ab, ca, a, ab});  // (a, ab, c) bisected at ca
  else
    out.insert(out.end(), {a, ab, c, ab, b, c});
}

// One pass. Returns false, leaving `r` as it was, when no edge is marked or the children
// would number more than max_triangles.
bool split_pass(Refining& r, const ToPixels& to_pixels, float tolerance, size_t max_triangles) {
  const EdgeTable edges = build_edges(r);
  Marks marks = mark_edges(r, edges, to_pixels, tolerance);
  close_marks(r.mesh, edges, marks);
  size_t split_corners = 0;
  for (uint32_t e : edges.of_corner) split_corners += marks.marked[e];  // each adds a child to its triangle
  const size_t children = r.mesh.indices.size() / 3 + split_corners;
  if (split_corners == 0 || children > max_triangles || r.mesh.positions.size() + split_corners > kNone) return false;
  // A midpoint per index pair (each side of a seam keeps its own normals and scalars), one new
  // place per edge between places.
  KeyIds midpoints(split_corners);
  std::vector<uint32_t> new_place(edges.ends.size(), kNone);
  auto midpoint = [&](uint32_t a, uint32_t b, uint32_t e) {
    bool added = false;
    const uint32_t m = midpoints.find_or_add(pair_key(a, b), static_cast<uint32_t>(r.mesh.positions.size()), added);
    if (!added) return m;
    mesh_detail::append_edge_midpoint(r.mesh, std::min(a, b), std::max(a, b));
    r.px.push_back(marks.mid_px[e]);
    if (new_place[e] == kNone) new_place[e] = r.place_count++;
    r.place.push_back(new_place[e]);
    return m;
  };
  std::vector<uint32_t> indices;
  indices.reserve(children * 3);
  for (size_t t = 0; 3 * t + 2 < r.mesh.indices.size(); ++t) {
    std::array<uint32_t, 3> m{kNone, kNone, kNone};
    for (size_t k = 0; k < 3; ++k)
      if (const uint32_t e = edges.of_corner[3 * t + k]; marks.marked[e])
        m[k] = midpoint(r.mesh.indices[3 * t + k], r.mesh.indices[3 * t + (k + 1) % 3], e);
    split_triangle(r.mesh, t, m, indices);
  }
  r.mesh.indices = std::move(indices);
  return true;
}

}  // namespace

Mesh subdivide_adaptive(const Mesh& mesh, const ToPixels& to_pixels, float tolerance_px, int max_levels,
                        size_t max_triangles) {
  mesh_detail::check_vertex_arrays(mesh, "subdivide_adaptive");
  if (!(tolerance_px > 0.0f) || !std::isfinite(tolerance_px))
    throw std::invalid_argument("subdivide_adaptive: tolerance_px must be positive and finite");
  Refining r{mesh, {}, {}, 0};
  r.px.reserve(mesh.positions.size());
  for (const glm::vec3& p : mesh.positions) r.px.push_back(to_pixels(p));
  assign_places(r);
  for (int level = 0; level < max_levels; ++level)
    if (!split_pass(r, to_pixels, tolerance_px, max_triangles)) break;
  return std::move(r.mesh);
}

}  // namespace pv
