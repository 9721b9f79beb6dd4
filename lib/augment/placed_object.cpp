#include "augment/placed_object.h"

#include <glm/gtc/matrix_transform.hpp>

namespace pv {

PlacedObject place_object(const SrfSolution& srf, const OmPlacement& placement, double base_z) {
  PlacedObject o;
  const double yaw = glm::radians(placement.yaw);
  const glm::dmat3 rz(glm::dvec3(std::cos(yaw), std::sin(yaw), 0.0), glm::dvec3(-std::sin(yaw), std::cos(yaw), 0.0),
                      glm::dvec3(0.0, 0.0, 1.0));
  o.orientation = srf.rotation * rz * placement.rotation;
  o.scale = placement.scale;
  o.contact = srf.origin + srf.rotation * glm::dvec3(placement.position, 0.0);
  o.center = o.contact - o.scale * (o.orientation * glm::dvec3(0.0, 0.0, base_z));
  return o;
}

glm::dvec3 orf_direction(const PlacedObject& o, const glm::dvec3& d) {
  return glm::normalize(glm::transpose(o.orientation) * d);
}

glm::dvec3 prf_point(const PlacedObject& o, const glm::dvec3& p) { return o.center + o.scale * (o.orientation * p); }

glm::dvec3 observation_direction(const PlacedObject& o) { return orf_direction(o, -o.center); }

}  // namespace pv
