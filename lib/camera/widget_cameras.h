// polyview camera: the local cameras of the widgets paper built from a widget's default camera:
// the unwrap widget's rotated camera (section 6.3) and the fish-eye's dollied camera (eq. 2).
#pragma once

#include <glm/glm.hpp>

#include "camera/camera.h"

namespace pv {

// C_rot: looks at `center` against the surface normal (from center + normal * distance, the
// default camera's distance to the center), with the default camera's up made orthogonal to the
// new view direction, its lens, viewport and depth range, and no cop (the destination sets it).
PvCamera unwrap_camera(const PvCamera& base, glm::vec3 center, glm::vec3 normal);

// Eq. 2a-2c: the default camera dollied along its view direction by f_d (1 - 1/m), f_d the depth
// of `center`, so things at that depth look m times larger; its cop moved by (p - p') so that
// the center stays where the default camera shows it.
PvCamera fisheye_camera(const PvCamera& base, glm::vec3 center, float magnification);

}  // namespace pv
