// Triangle soups (every triangle with corners of its own: STL, many exporters) welded into a mesh
// with shared vertices, and smooth normals that keep hard edges above a crease angle.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>

#include "mesh/mesh.h"

namespace pv {

namespace {

// A float's bits with -0 folded into +0, so that the two zeros weld.
uint32_t bits(float v) {
  v += 0.0f;
  uint32_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

using PositionKey = std::array<uint32_t, 3>;
PositionKey position_key(const glm::vec3& p) { return {bits(p.x), bits(p.y), bits(p.z)}; }

// Every vertex's position class (0..n-1, in the order of the sorted positions) and the class count.
std::vector<uint32_t> position_classes(const Mesh& mesh, uint32_t& count) {
  std::vector<uint32_t> order(mesh.positions.size());
  for (uint32_t v = 0; v < order.size(); ++v) order[v] = v;
  std::vector<PositionKey> keys(order.size());
  for (uint32_t v = 0; v < order.size(); ++v) keys[v] = position_key(mesh.positions[v]);
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return keys[a] < keys[b]; });
  std::vector<uint32_t> cls(order.size());
  count = 0;
  for (size_t i = 0; i < order.size(); ++i) {
    if (i > 0 && keys[order[i]] != keys[order[i - 1]]) ++count;
    cls[order[i]] = count;
  }
  if (!order.empty()) ++count;
  return cls;
}

// Corners round one position past which its corners are smoothed without the crease test.
constexpr uint32_t kMaxCreaseFaces = 256;

// The corners round each position class, in corner order (compressed rows: corners[start[c]..start[c+1])).
struct CornersAround {
  std::vector<uint32_t> start, corners;
};
CornersAround corners_around(const Mesh& mesh, const std::vector<uint32_t>& cls, uint32_t classes) {
  CornersAround r;
  r.start.assign(classes + 1, 0);
  for (uint32_t i : mesh.indices) ++r.start[cls[i] + 1];
  for (uint32_t c = 0; c < classes; ++c) r.start[c + 1] += r.start[c];
  r.corners.resize(mesh.indices.size());
  std::vector<uint32_t> fill(r.start.begin(), r.start.end() - 1);
  for (uint32_t k = 0; k < mesh.indices.size(); ++k) r.corners[fill[cls[mesh.indices[k]]]++] = k;
  return r;
}

// The triangle's angle at corner k (radians; 0 at a degenerate corner).
double corner_angle(const Mesh& mesh, uint32_t k) {
  const uint32_t t = k - k % 3;
  const glm::dvec3 p(mesh.positions[mesh.indices[k]]);
  const glm::dvec3 a = glm::dvec3(mesh.positions[mesh.indices[t + (k + 1) % 3]]) - p;
  const glm::dvec3 b = glm::dvec3(mesh.positions[mesh.indices[t + (k + 2) % 3]]) - p;
  const double la = glm::length(a), lb = glm::length(b);
  if (!(la > 0.0 && lb > 0.0) || !std::isfinite(la * lb)) return 0.0;
  return std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0));
}

// The normal of one corner: the angle-weighted sum of the unit normals of the faces round its
// position that lie within the crease of `reference` (all of them without one). Corners with the
// same set of faces sum them in the same order, so their normals are equal to the bit and weld.
glm::vec3 corner_normal(const CornersAround& around, uint32_t position, const std::vector<glm::dvec3>& weighted,
                        const std::vector<glm::dvec3>& unit, const glm::dvec3* reference, double cos_crease) {
  glm::dvec3 sum(0.0);
  for (uint32_t i = around.start[position]; i < around.start[position + 1]; ++i) {
    const uint32_t k = around.corners[i];
    // The slack keeps a corner's own face (and coplanar ones) in at crease 0 despite rounding.
    if (!reference || glm::dot(unit[k / 3], *reference) >= cos_crease - 1e-9) sum += weighted[k];
  }
  const double len = glm::length(sum);
  return len > 0.0 && std::isfinite(len) ? glm::vec3(sum / len) : glm::vec3(0.0f, 0.0f, 1.0f);
}

// The first face round `position` with an area (a reference for a degenerate face), or null.
const glm::dvec3* first_proper_face(const CornersAround& around, uint32_t position, const std::vector<glm::dvec3>& unit) {
  for (uint32_t i = around.start[position]; i < around.start[position + 1]; ++i)
    if (unit[around.corners[i] / 3] != glm::dvec3(0.0)) return &unit[around.corners[i] / 3];
  return nullptr;
}

// One output vertex per distinct (position class, corner normal, scalars), numbered in the order
// the corners first use them; sorting keeps it O(n log n) however many corners meet at a point.
Mesh weld_corners(const Mesh& mesh, const std::vector<uint32_t>& cls, const std::vector<glm::vec3>& normals) {
  const auto less = [&](uint32_t a, uint32_t b) {
    const uint32_t va = mesh.indices[a], vb = mesh.indices[b];
    if (cls[va] != cls[vb]) return cls[va] < cls[vb];
    const PositionKey na = position_key(normals[a]), nb = position_key(normals[b]);
    if (na != nb) return na < nb;
    for (const VertexScalar& s : mesh.scalars)
      if (bits(s.values[va]) != bits(s.values[vb])) return bits(s.values[va]) < bits(s.values[vb]);
    return false;
  };
  std::vector<uint32_t> order(mesh.indices.size());
  for (uint32_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), less);
  std::vector<uint32_t> group(order.size());
  uint32_t groups = 0;
  for (size_t i = 0; i < order.size(); ++i) {
    if (i > 0 && less(order[i - 1], order[i])) ++groups;
    group[order[i]] = groups;
  }
  std::vector<uint32_t> made(order.size(), UINT32_MAX);  // group -> output vertex
  std::vector<uint32_t> source;                         // output vertex -> input vertex it copies
  Mesh out;
  out.indices.resize(mesh.indices.size());
  for (size_t k = 0; k < mesh.indices.size(); ++k) {
    uint32_t& o = made[group[k]];
    if (o == UINT32_MAX) {
      o = static_cast<uint32_t>(source.size());
      source.push_back(mesh.indices[k]);
      out.positions.push_back(mesh.positions[mesh.indices[k]]);
      out.normals.push_back(normals[k]);
    }
    out.indices[k] = o;
  }
  for (const VertexScalar& s : mesh.scalars) {
    VertexScalar copy{s.name, std::vector<float>(source.size())};
    for (size_t o = 0; o < source.size(); ++o) copy.values[o] = s.values[source[o]];
    out.scalars.push_back(std::move(copy));
  }
  return out;
}

}  // namespace

bool is_triangle_soup(const Mesh& mesh) {
  if (mesh.indices.size() < 6) return false;  // one triangle shares nothing either way
  std::vector<uint8_t> used(mesh.positions.size(), 0);
  for (uint32_t i : mesh.indices) {
    if (used[i]) return false;
    used[i] = 1;
  }
  // A surface cut into facets repeats each position at about six corners; triangles that only
  // touch here and there (instances, a scatter) are left as the file has them.
  uint32_t positions = 0;
  position_classes(mesh, positions);
  return 2 * static_cast<size_t>(positions) <= mesh.indices.size();
}

bool has_facet_normals(const Mesh& mesh) {
  if (mesh.normals.size() != mesh.positions.size()) return true;  // none: computed per face
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::vec3& n0 = mesh.normals[mesh.indices[t]];
    for (int k = 1; k < 3; ++k)
      if (glm::dot(n0, mesh.normals[mesh.indices[t + k]]) < 1.0f - 1e-6f) return false;
  }
  return true;
}

Mesh weld_with_creases(const Mesh& mesh, float crease_degrees) {
  uint32_t classes = 0;
  const std::vector<uint32_t> cls = position_classes(mesh, classes);
  const size_t triangles = mesh.indices.size() / 3;
  std::vector<glm::dvec3> unit(triangles);
  for (size_t t = 0; t < triangles; ++t) {
    const glm::dvec3 p0(mesh.positions[mesh.indices[3 * t]]);
    const glm::dvec3 n = glm::cross(glm::dvec3(mesh.positions[mesh.indices[3 * t + 1]]) - p0,
                                    glm::dvec3(mesh.positions[mesh.indices[3 * t + 2]]) - p0);
    const double len = glm::length(n);
    unit[t] = len > 0.0 && std::isfinite(len) ? n / len : glm::dvec3(0.0);
  }
  // Weighted by the corner's angle: a face counts as much however its side is triangulated
  // (CAD exports' long slivers, a quad's two triangles at one corner but one at the next).
  std::vector<glm::dvec3> weighted(mesh.indices.size());
  for (uint32_t k = 0; k < weighted.size(); ++k) weighted[k] = unit[k / 3] * corner_angle(mesh, k);
  const CornersAround around = corners_around(mesh, cls, classes);
  const double cos_crease = std::cos(static_cast<double>(crease_degrees) * std::numbers::pi / 180.0);
  std::vector<glm::vec3> normals(mesh.indices.size());
  for (size_t k = 0; k < mesh.indices.size(); ++k) {
    const uint32_t c = cls[mesh.indices[k]];
    // Past kMaxCreaseFaces corners round one position the crease test (quadratic in them) is
    // skipped there: such fans are rare in real meshes and must not stall a hostile file.
    const bool smooth = crease_degrees >= 180.0f || around.start[c + 1] - around.start[c] > kMaxCreaseFaces;
    const glm::dvec3* reference = nullptr;
    if (!smooth) reference = unit[k / 3] != glm::dvec3(0.0) ? &unit[k / 3] : first_proper_face(around, c, unit);
    normals[k] = corner_normal(around, c, weighted, unit, reference, cos_crease);
  }
  return weld_corners(mesh, cls, normals);
}

Mesh weld_identical(const Mesh& mesh) {
  uint32_t classes = 0;
  const std::vector<uint32_t> cls = position_classes(mesh, classes);
  std::vector<glm::vec3> normals(mesh.indices.size());
  for (size_t k = 0; k < mesh.indices.size(); ++k) normals[k] = mesh.normals[mesh.indices[k]];
  return weld_corners(mesh, cls, normals);
}

Mesh share_soup_vertices(Mesh mesh, float crease_degrees) {
  if (!is_triangle_soup(mesh)) return mesh;
  return has_facet_normals(mesh) ? weld_with_creases(mesh, crease_degrees) : weld_identical(mesh);
}

}  // namespace pv
