// Edge midpoints for subdivision: every per-vertex array grows by one value, so scalars stay aligned.

#include <stdexcept>
#include <string>

#include "mesh/edge_midpoint.h"

namespace pv::mesh_detail {

uint32_t append_edge_midpoint(Mesh& mesh, uint32_t a, uint32_t b) {
  const bool with_normals = mesh.normals.size() == mesh.positions.size();
  const auto index = static_cast<uint32_t>(mesh.positions.size());
  const glm::vec3 p = 0.5f * (mesh.positions[a] + mesh.positions[b]);  // copied first: push_back may reallocate
  mesh.positions.push_back(p);
  if (with_normals) {
    const glm::vec3 n = mesh.normals[a] + mesh.normals[b];
    // Opposite normals (a crease folded flat) have no mean direction: keep a's.
    mesh.normals.push_back(glm::length(n) > 1e-12f ? glm::normalize(n) : mesh.normals[a]);
  }
  for (VertexScalar& s : mesh.scalars) s.values.push_back(0.5f * (s.values[a] + s.values[b]));
  return index;
}

void check_vertex_arrays(const Mesh& mesh, const char* caller) {
  const std::size_t n = mesh.positions.size();
  auto fail = [&](const std::string& what) { throw std::invalid_argument(std::string(caller) + ": " + what); };
  if (!mesh.normals.empty() && mesh.normals.size() != n)
    fail(std::to_string(mesh.normals.size()) + " normals for " + std::to_string(n) + " positions");
  for (const VertexScalar& s : mesh.scalars)
    if (s.values.size() != n)
      fail("scalar " + s.name + " has " + std::to_string(s.values.size()) + " values for " + std::to_string(n) +
           " positions");
  if (mesh.indices.size() % 3 != 0) fail(std::to_string(mesh.indices.size()) + " indices, not a multiple of 3");
  for (uint32_t i : mesh.indices)
    if (i >= n) fail("vertex index " + std::to_string(i) + " out of range (" + std::to_string(n) + " positions)");
}

}  // namespace pv::mesh_detail
