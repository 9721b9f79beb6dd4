// polyview pano: a dewarped view, the pinhole view (pan, tilt, fov or focal length) from the
// panorama center C_P, and its camera (K, R) to project PRF points into it and pixels back to rays.
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <string>

#include "camera/panorama_view.h"  // DewarpedView

namespace pv {

// Camera coordinates are OpenCV's (x right, y down, z forward); pixel (0, 0)'s center is at
// (0, 0). A PRF point P (C_P = origin) is seen at K R P.
struct PinholeCamera {
  glm::dmat3 K{1.0};  // [f 0 cx; 0 f cy; 0 0 1], cx = (W - 1)/2, cy = (H - 1)/2
  glm::dmat3 R{1.0};  // PRF -> camera; rows r, -u, f (f = the view direction, u = df/dtilt, r = f x u)
  int width = 0;
  int height = 0;
};

// Throws InputError (file `source`, e.g. "--view") unless pan and tilt are finite, tilt in
// [-90, 90], fov_y in (0, 180) or focal_px > 0, and the size is 1..16384 each way.
void validate_view(const DewarpedView& view, const std::string& source);

double focal_length_px(const DewarpedView& view);  // focal_px, or (H/2) / tan(fov_y/2)
PinholeCamera view_camera(const DewarpedView& view);

// The unit PRF ray through a pixel (fractional pixels allowed).
glm::dvec3 ray_of_pixel(const PinholeCamera& camera, const glm::dvec2& pixel);
// Where a PRF direction (or point, C_P being the origin) is seen; none when it is not in front.
std::optional<glm::dvec2> pixel_of_direction(const PinholeCamera& camera, const glm::dvec3& direction);

// (x, y, 1) in pixels -> PRF ray (not unit): R^T K^-1, the dewarp program's pixel_to_world.
glm::dmat3 pixel_to_world(const PinholeCamera& camera);

}  // namespace pv
