// polyview mesh (internal): tubes swept along curves and surfaces of revolution, the pieces of the procedural shapes.
// Tubes use rotation-minimising frames so that they do not twist (Wang et al. 2008, "double reflection").
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "mesh/mesh.h"

namespace pv::mesh_detail {

struct TubeSpec {
  std::vector<glm::dvec3> centre;  // the curve's samples, in order; a closed loop does not repeat the first
  double radius = 0.1;
  int sides = 16;            // vertices round each ring
  bool closed_loop = false;  // join the last ring to the first (a knot); otherwise the ends are capped
};

// A closed tube: rings of `sides` vertices (sides * centre.size() in all, with radial normals),
// faces counter-clockwise seen from outside; open ends get flat caps fanned over the end rings.
Mesh sweep_tube(const TubeSpec& spec);

// One smooth piece of a profile in the (r, y) half-plane, all of it with the same outward normal;
// corners between pieces therefore stay sharp. A point with r = 0 becomes a single pole vertex.
struct ProfilePiece {
  std::vector<glm::dvec2> points;  // (r, y)
  glm::dvec2 normal{1.0, 0.0};     // (n_r, n_y), pointing out of the solid
};

// Revolves the pieces about the y axis in `segments` steps; each piece's faces are wound so that
// their geometric normal agrees with the piece's declared normal.
Mesh revolve_profile(const std::vector<ProfilePiece>& pieces, int segments);

}  // namespace pv::mesh_detail
