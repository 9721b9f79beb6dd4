#include "ibr/view_geometry.h"

#include <cmath>

namespace pv {

glm::dvec3 camera_center(const ObjectMovie& om, const OmView& view) {
  return om.radius * pan_tilt_direction(view.pan, view.tilt);
}

glm::dmat3 camera_rotation(double pan_degrees, double tilt_degrees) {
  const glm::dvec3 forward = -pan_tilt_direction(pan_degrees, tilt_degrees);
  const glm::dvec3 up = pan_tilt_up(pan_degrees, tilt_degrees);
  const glm::dvec3 right = glm::cross(forward, up);
  // glm is column-major: the matrix with columns r, -u, f, transposed, has them as rows.
  return glm::transpose(glm::dmat3(right, -up, forward));
}

glm::dmat3 intrinsic_matrix(const Intrinsics& k) {
  glm::dmat3 m(1.0);
  m[0][0] = k.fx;
  m[1][1] = k.fy;
  m[2][0] = k.cx;
  m[2][1] = k.cy;
  return m;
}

glm::dvec2 project_to_pixels(const glm::dmat3& K, const glm::dmat3& R, const glm::dvec3& center,
                             const glm::dvec3& point) {
  const glm::dvec3 p = K * (R * (point - center));
  return {p.x / p.z, p.y / p.z};
}

}  // namespace pv
