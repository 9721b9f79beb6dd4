// polyview camera: the one range a vertical field of view may take, for every reader that takes
// one (a scene's camera, an augmented view, a dewarped view, an object movie's capture).
#pragma once

namespace pv {

// Degrees in (0, 180): a pinhole sees less than a half-space. False for NaN.
constexpr bool is_field_of_view(double degrees) { return degrees > 0.0 && degrees < 180.0; }

}  // namespace pv
