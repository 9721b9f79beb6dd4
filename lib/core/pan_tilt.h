// polyview core: pan and tilt, the one convention for directions in the program's z-up frames:
// the panorama's (PRF, seen from its center C_P) and the object movies' (ORF, the direction from
// the object's center towards the camera). docs/CONVENTIONS.md, "Pan and tilt".
#pragma once

#include <glm/glm.hpp>

namespace pv {

// Degrees. pan in (-180, 180]: 0 along +x, turning clockwise seen from above (from +x towards -y:
// to the right of a viewer who looks along +x with z up; a panorama's columns, left to right;
// the camera's place round an object on a turntable that turns counterclockwise). tilt in
// [-90, 90], up positive; pan 0 at the poles.
struct PanTilt {
  double pan = 0.0;
  double tilt = 0.0;
};

// The unit direction (cos t cos p, -cos t sin p, sin t) of pan p, tilt t.
glm::dvec3 pan_tilt_direction(double pan_degrees, double tilt_degrees);
// d pan_tilt_direction / d tilt, a unit vector: the image's up for a camera that looks back along
// the direction (z projected; at the poles, the pan's meridian).
glm::dvec3 pan_tilt_up(double pan_degrees, double tilt_degrees);
// The angles of a direction (any length > 0).
PanTilt pan_tilt_of(const glm::dvec3& direction);

}  // namespace pv
