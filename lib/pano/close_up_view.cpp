// The close-up as a pinhole view from C_P, as the paper's authoring system finds it: the close-up's
// centre and four corners mapped by the homography into the dewarped view, then to rays from C_P.
#include <cmath>

#include "camera/lens.h"
#include "core/error.h"
#include "pano/close_up.h"
#include "pano/pano_mapping.h"

namespace pv {

DewarpedView close_up_view(const CloseUp& c, const glm::dmat3& homography) {
  const int width = c.image.width, height = c.image.height;
  if (width < 1 || height < 1)
    throw InputError(c.file, "image", "the close-up image is empty; expected at least 1x1 pixels");
  // Close-up pixel -> PRF ray: H to the view's pixels, then R_v^T K_v^-1. The sign is fixed so that the
  // centre maps in front of the view (w > 0); the rays of H x are then the close-up's own.
  const glm::dvec3 centre_px(0.5 * (width - 1), 0.5 * (height - 1), 1.0);
  const double w = (homography * centre_px).z;
  if (!(std::abs(w) > 0.0) || !std::isfinite(w))
    throw InputError(
        c.file, "homography",
        "sends the close-up's centre to infinity in the view; expected a close-up seen in front of the view");
  const glm::dmat3 to_ray = pixel_to_world(view_camera(c.view)) * (homography * (w > 0.0 ? 1.0 : -1.0));
  const glm::dvec3 centre = glm::normalize(to_ray * centre_px);

  // A corner at distance D from the principal point (the centre: cx = (W-1)/2, no skew, no roll) makes
  // the angle theta with the axis, tan theta = D / f. D is the same for the four corners; f = D / the mean
  // tan theta (least squares in tan theta).
  const double d = 0.5 * std::hypot(width, height);
  const glm::dvec2 corners[4] = {{-0.5, -0.5}, {width - 0.5, -0.5}, {width - 0.5, height - 0.5}, {-0.5, height - 0.5}};
  double mean_tan = 0.0;
  for (const glm::dvec2& corner : corners) {
    const glm::dvec3 r = glm::normalize(to_ray * glm::dvec3(corner, 1.0));
    const double cosine = glm::dot(centre, r), sine = glm::length(glm::cross(centre, r));
    if (!(cosine > 0.0))
      throw InputError(c.file, "homography",
                       "puts a corner of the close-up 90 degrees or more from its centre; expected a pinhole "
                       "close-up narrower than 180 degrees");
    mean_tan += 0.25 * sine / cosine;
  }

  DewarpedView v;
  const PanTilt angles = pan_tilt_of(centre);
  v.pan = angles.pan;
  v.tilt = angles.tilt;
  v.focal_px = d / mean_tan;
  v.fov_y = fov_from_focal(v.focal_px, double(height));
  v.width = width;
  v.height = height;
  return v;
}

}  // namespace pv
