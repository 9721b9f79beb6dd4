#include "core/pan_tilt.h"

#include <cmath>

namespace pv {

glm::dvec3 pan_tilt_direction(double pan_degrees, double tilt_degrees) {
  const double p = glm::radians(pan_degrees), t = glm::radians(tilt_degrees);
  return {std::cos(t) * std::cos(p), -std::cos(t) * std::sin(p), std::sin(t)};
}

glm::dvec3 pan_tilt_up(double pan_degrees, double tilt_degrees) {
  const double p = glm::radians(pan_degrees), t = glm::radians(tilt_degrees);
  return {-std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)};
}

PanTilt pan_tilt_of(const glm::dvec3& direction) {
  const glm::dvec3 d = glm::normalize(direction);
  const double horizontal = std::hypot(d.x, d.y);
  PanTilt out;
  out.tilt = glm::degrees(std::atan2(d.z, horizontal));
  out.pan = horizontal > 0.0 ? glm::degrees(std::atan2(-d.y, d.x)) : 0.0;
  if (out.pan == -180.0) out.pan = 180.0;
  return out;
}

}  // namespace pv
