#include "pano/pano_mapping.h"

#include <cmath>

namespace pv {

glm::dvec3 pano_direction(double pan_degrees, double tilt_degrees) {
  const double p = glm::radians(pan_degrees), t = glm::radians(tilt_degrees);
  return {std::cos(t) * std::cos(p), -std::cos(t) * std::sin(p), std::sin(t)};
}

PanoAngles pano_angles_of(const glm::dvec3& direction) {
  const glm::dvec3 d = glm::normalize(direction);
  const double horizontal = std::hypot(d.x, d.y);
  PanoAngles out;
  out.tilt = glm::degrees(std::atan2(d.z, horizontal));
  out.pan = horizontal > 0.0 ? glm::degrees(std::atan2(-d.y, d.x)) : 0.0;
  if (out.pan == -180.0) out.pan = 180.0;
  return out;
}

glm::vec4 pano_map_of(const Panorama& panorama) {
  const bool cylinder = panorama.projection == PanoProjection::Cylindrical;
  return {cylinder ? 1.0f : 0.0f, cylinder ? static_cast<float>(cylinder_tan_half(panorama)) : 0.0f, 0.0f, 0.0f};
}

}  // namespace pv
