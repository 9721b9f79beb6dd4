// Test helpers: measures of a mesh that known answers are stated in.
#pragma once

#include <cstddef>

#include <glm/glm.hpp>

#include "mesh/mesh.h"

namespace pv::test {

// Signed volume by the divergence theorem: positive for a closed mesh wound counter-clockwise
// seen from outside.
inline double signed_volume(const Mesh& m) {
  double v = 0.0;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const glm::dvec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]), c(m.positions[m.indices[t + 2]]);
    v += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return v;
}

}  // namespace pv::test
