// Vertex normals and bounds of a triangle mesh.

#include <cmath>

#include "mesh/mesh.h"

namespace pv {

void compute_normals(Mesh& mesh) {
  // Sum in double: the cross product's length is twice the triangle's area, so summing the
  // unnormalised face normals weights each face by its area; large meshes need the precision.
  std::vector<glm::dvec3> sum(mesh.positions.size(), glm::dvec3(0.0));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    const glm::dvec3 p0(mesh.positions[i0]);
    const glm::dvec3 face = glm::cross(glm::dvec3(mesh.positions[i1]) - p0, glm::dvec3(mesh.positions[i2]) - p0);
    sum[i0] += face;
    sum[i1] += face;
    sum[i2] += face;
  }
  mesh.normals.resize(mesh.positions.size());
  for (std::size_t v = 0; v < sum.size(); ++v) {
    const double len = glm::length(sum[v]);
    // A vertex on no triangle, or only on degenerate ones, has no direction; +z is a harmless default.
    mesh.normals[v] = len > 0.0 && std::isfinite(len) ? glm::vec3(sum[v] / len) : glm::vec3(0.0f, 0.0f, 1.0f);
  }
}

Bounds mesh_bounds(const Mesh& mesh) {
  if (mesh.positions.empty()) return {};
  Bounds b{mesh.positions[0], mesh.positions[0]};
  for (const glm::vec3& p : mesh.positions) {
    b.min = glm::min(b.min, p);
    b.max = glm::max(b.max, p);
  }
  return b;
}

}  // namespace pv
