// Uniform (midpoint) subdivision of triangle meshes.
#include <cstdint>
#include <unordered_map>

#include "mesh/edge_midpoint.h"
#include "mesh/mesh.h"

namespace pv {
namespace {

// One level: appends a vertex per edge (found once through a map keyed by the sorted end
// indices) and replaces each triangle (a, b, c) by (a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca).
Mesh subdivide_once(const Mesh& in) {
  Mesh out;
  out.positions = in.positions;
  out.normals = in.normals;
  out.scalars = in.scalars;
  out.indices.reserve(in.indices.size() * 4);
  std::unordered_map<uint64_t, uint32_t> midpoints;
  midpoints.reserve(in.indices.size());
  auto midpoint = [&](uint32_t a, uint32_t b) {
    const uint64_t key = a < b ? (uint64_t{a} << 32) | b : (uint64_t{b} << 32) | a;
    const auto found = midpoints.find(key);
    if (found != midpoints.end()) return found->second;
    const uint32_t m = mesh_detail::append_edge_midpoint(out, a, b);
    midpoints.emplace(key, m);
    return m;
  };
  for (size_t t = 0; t + 2 < in.indices.size(); t += 3) {
    const uint32_t a = in.indices[t], b = in.indices[t + 1], c = in.indices[t + 2];
    const uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    out.indices.insert(out.indices.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
  }
  return out;
}

}  // namespace

Mesh subdivide_uniform(const Mesh& mesh, int levels) {
  mesh_detail::check_vertex_arrays(mesh, "subdivide_uniform");
  Mesh out = mesh;
  for (int i = 0; i < levels; ++i) out = subdivide_once(out);
  return out;
}

}  // namespace pv
