// polyview ibr: the range of directions an object movie's views cover, in pan and tilt: what a
// direction is checked against and what an error about a direction outside it states.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ibr/view_geometry.h"

namespace pv {

// Pans from pan_start counter-clockwise over pan_span degrees (360 = the whole circle), tilts in
// [tilt_min, tilt_max]; degrees.
struct CapturedRange {
  double pan_start = 0.0;   // in (-180, 180]
  double pan_span = 360.0;  // [0, 360]
  double tilt_min = -90.0, tilt_max = 90.0;
  bool full_pan() const { return pan_span >= 360.0; }
};

// The range of the given directions. Tilts: their extremes. Pans (of the views off the poles):
// sorted round the circle, the largest gap between neighbours is the uncaptured part, unless it
// is less than 1.5 times the second largest (a ring of pan columns with no hole, jittered or
// not: the gaps between columns are all alike): then the pans cover the whole circle.
CapturedRange captured_range(const std::vector<PanTilt>& directions);

// Whether a unit direction is inside the range, widened by `tolerance` degrees on every side.
bool in_captured_range(const CapturedRange& range, const glm::dvec3& direction, double tolerance);

// "pan 0..90, tilt 0..60" (pans as the start and end going counter-clockwise), or "pan all".
std::string describe_range(const CapturedRange& range);

}  // namespace pv
