// polyview ibr: a path of view directions for morph sequences: waypoints
// "PAN:TILT,PAN:TILT,..." (degrees), sampled at evenly spaced arc lengths along
// the great circles between them.
#pragma once

#include <string>
#include <vector>

#include "ibr/view_geometry.h"

namespace pv {

// Parses "P0:T0,P1:T1,..." (at least one waypoint; tilt in [-90, 90]). Throws
// InputError naming `option` and the waypoint.
std::vector<PanTilt> parse_direction_path(const std::string& text, const std::string& option);

// `frames` directions from the first waypoint to the last (both included; one
// frame = the first), evenly spaced by arc length along the great-circle arcs
// between consecutive waypoints. Throws InputError for frames < 1 or
// consecutive waypoints that are opposite directions (no unique great circle
// joins them).
std::vector<PanTilt> sample_direction_path(const std::vector<PanTilt>& waypoints, int frames,
                                           const std::string& option);

}  // namespace pv
