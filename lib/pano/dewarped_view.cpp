#include "pano/dewarped_view.h"

#include <cmath>

#include "camera/field_of_view.h"
#include "camera/lens.h"
#include "core/error.h"
#include "core/resource_limits.h"
#include "pano/pano_mapping.h"

namespace pv {

void validate_view(const DewarpedView& v, const std::string& source) {
  auto text = [](double x) {
    char s[32];
    std::snprintf(s, sizeof(s), "%g", x);
    return std::string(s);
  };
  if (!std::isfinite(v.pan)) throw InputError(source, "pan", "is not finite; expected a finite number of degrees");
  if (!(v.tilt >= -90.0 && v.tilt <= 90.0))
    throw InputError(source, "tilt", "is " + text(v.tilt) + "; expected degrees in [-90, 90]");
  if (v.focal_px > 0.0) {
    if (!std::isfinite(v.focal_px))
      throw InputError(source, "focal", "is not finite; expected a finite number of pixels");
  } else if (!is_field_of_view(v.fov_y)) {
    throw InputError(source, "fov", "is " + text(v.fov_y) + "; expected a vertical field of view in (0, 180) degrees");
  }
  if (v.width < 1 || v.height < 1 || v.width > kMaxImageSide || v.height > kMaxImageSide)
    throw InputError(source, "size",
                     "is " + std::to_string(v.width) + "x" + std::to_string(v.height) + "; expected 1.." +
                         std::to_string(kMaxImageSide) + " pixels each way");
}

double focal_length_px(const DewarpedView& v) {
  if (v.focal_px > 0.0) return v.focal_px;
  return focal_from_fov(v.fov_y, double(v.height));
}

PinholeCamera view_camera(const DewarpedView& v) {
  PinholeCamera c;
  c.width = v.width;
  c.height = v.height;
  const double f = focal_length_px(v);
  c.K = glm::dmat3(1.0);
  c.K[0][0] = c.K[1][1] = f;  // glm is column-major: K[2] is the third column (cx, cy, 1)
  c.K[2][0] = 0.5 * (v.width - 1);
  c.K[2][1] = 0.5 * (v.height - 1);
  const glm::dvec3 forward = pan_tilt_direction(v.pan, v.tilt);
  // d forward / d tilt: the PRF's z projected onto the image plane, defined at the poles too
  // (there the image's up is the meridian of the view's pan).
  const glm::dvec3 up = pan_tilt_up(v.pan, v.tilt);
  const glm::dvec3 right = glm::cross(forward, up);
  c.R = glm::transpose(glm::dmat3(right, -up, forward));  // rows r, -u, f
  return c;
}

glm::dmat3 pixel_to_world(const PinholeCamera& c) { return glm::transpose(c.R) * glm::inverse(c.K); }

glm::dvec3 ray_of_pixel(const PinholeCamera& c, const glm::dvec2& pixel) {
  return glm::normalize(pixel_to_world(c) * glm::dvec3(pixel, 1.0));
}

std::optional<glm::dvec2> pixel_of_direction(const PinholeCamera& c, const glm::dvec3& direction) {
  const glm::dvec3 q = c.K * (c.R * direction);
  if (!(q.z > 0.0)) return std::nullopt;
  return glm::dvec2(q.x / q.z, q.y / q.z);
}

}  // namespace pv
