// polyview camera: the pinhole lens, field of view <-> focal length, written once for every module
// (PvCamera's zoom lens.x, the dewarped panorama view's and the object-movie capture's focal_px).
#pragma once

#include <cmath>

#include <glm/glm.hpp>

namespace pv {

// The focal length of a pinhole whose vertical field of view is fov_y_degrees (in (0, 180)), in the
// units of an image `height` high: (height / 2) / tan(fov_y / 2). The default height 2 is canonical
// screen space (y_s in [-1, 1]), where it is PvCamera's zoom 1 / tan(fov_y / 2); pass the height in
// pixels for a focal length in pixels.
template <class T>
T focal_from_fov(T fov_y_degrees, T height = T(2)) {
  return T(0.5) * height / std::tan(glm::radians(fov_y_degrees) * T(0.5));
}

// The inverse: the vertical field of view, degrees, of focal length `focal` over an image `height` high.
template <class T>
T fov_from_focal(T focal, T height = T(2)) {
  return glm::degrees(T(2) * std::atan(T(0.5) * height / focal));
}

}  // namespace pv
