// polyview pano: the shadow reference frame (SRF) of the augmented-panoramas paper from four
// clicked vertices of a cuboid in a dewarped view: O and the far ends of its three edges X, Y, Z.
// The two roots of a quadratic are the Necker pair; both are returned (docs/PANORAMAS.md).
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "pano/dewarped_view.h"

namespace pv {

inline constexpr double kSrfOriginDistance = 1000.0;  // |O - C_P|: the paper's choice of scale

struct SrfClicks {
  glm::dvec2 o{0.0}, x{0.0}, y{0.0}, z{0.0};  // view pixels (fractions allowed)
};

struct SrfSolution {
  glm::dvec3 depths{0.0};        // a, b, c: X = a r_X, Y = b r_Y, Z = c r_Z (PRF units, |O| = 1000)
  glm::dvec3 origin{0.0};        // O = 1000 r_O (PRF)
  glm::dvec3 ends[3] = {};       // X, Y, Z (PRF)
  glm::dvec3 edge_lengths{0.0};  // |X - O|, |Y - O|, |Z - O|, in the same units
  // SRF -> PRF: columns are the SRF's unit axes x = O->X, y = O->Y, z = O->Z when right-handed,
  // z = -(O->Z) when left-handed, so it is always a proper rotation.
  glm::dmat3 rotation{1.0};
  bool right_handed = true;                  // (X - O) x (Y - O) points along Z - O
  double orthogonality_error_degrees = 0.0;  // the largest |angle - 90| between two edges
};

struct SrfResult {
  std::vector<SrfSolution> solutions;  // the Necker pair's roots with a, b, c > 0 (one or two)
  int default_solution = 0;            // the right-handed one when there is one
  std::vector<std::string> rejected;   // why a root was dropped (an edge end behind C_P, ...)
};

// Throws InputError (file `source`, e.g. "--points") when the clicks are degenerate: a point
// outside the view, two points less than a pixel apart, O and two edge ends on one line (a face
// seen edge-on), or rays that cannot meet the constraints (no real root; no root with every
// edge end in front of C_P). The message says which points and why.
SrfResult solve_srf(const PinholeCamera& camera, const SrfClicks& clicks, const std::string& source);

}  // namespace pv
