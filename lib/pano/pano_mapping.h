// polyview pano: the panorama's mapping from world directions to texture coordinates, compiled
// from the same source as the dewarp fragment program (shaders/pano_mapping.glsl), and the pan /
// tilt angles of the panorama frame (PRF: z up, x = pan 0 tilt 0, pan to the right).
#pragma once

#include <glm/glm.hpp>

#define PV_FN inline
namespace pv::glsl {
using namespace glm;
#include "pano_mapping.glsl"
}  // namespace pv::glsl
#undef PV_FN

#include "pano/panorama.h"

namespace pv {

// Angles of a direction from C_P, degrees: pan in (-180, 180], right positive, 0 = the panorama's
// center column; tilt in [-90, 90], up positive (pan 0 at the poles).
struct PanoAngles {
  double pan = 0.0;
  double tilt = 0.0;
};

// The unit PRF direction (cos t cos p, -cos t sin p, sin t) of pan p, tilt t (degrees).
glm::dvec3 pano_direction(double pan_degrees, double tilt_degrees);
PanoAngles pano_angles_of(const glm::dvec3& direction);

// pv_pano_uv's `map` argument for a panorama: (projection, tan(vfov/2), 0, 0).
glm::vec4 pano_map_of(const Panorama& panorama);

}  // namespace pv
