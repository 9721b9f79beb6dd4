// polyview ibr: the directions an object movie is captured from: "A:B:STEP" ranges of pan and
// tilt expanded into views (one at each pole), optionally jittered by a seeded generator.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ibr/view_geometry.h"

namespace pv {

// Degrees: first, first + step, ... up to last (inclusive).
struct AngleSteps {
  double first = 0.0, last = 0.0, step = 0.0;
};

// How errors name each capture setting: by default the CaptureSettings field; a caller with other
// names for them (om capture's flags "--pan", "--fov") gives its own, so that the library never
// names a command line.
struct CaptureNames {
  std::string pan = "pan", tilt = "tilt", jitter = "jitter", size = "size", fov_y = "fov_y", radius = "radius";
};

// "A:B:STEP" (STEP > 0, A <= B) or "A" (one angle). Throws InputError(option, "", ...): `option`
// is the setting's name (a CaptureNames entry).
AngleSteps parse_angle_steps(const std::string& text, const std::string& option);

// The views' directions, tilt-major (each tilt's pans in order). Pans repeating an earlier one
// modulo 360 are dropped (0:360:30 gives 12); a tilt of +-90 gives one view (the first pan).
// Tilts must lie in [-90, 90]. With jitter > 0, every pan and tilt moves by a uniform amount in
// [-jitter, jitter] from std::mt19937(seed) (tilts clamped to [-90, 90]); jitter must be under
// half of each step so views cannot swap or meet. Throws InputError naming the setting by `names`.
std::vector<PanTilt> plan_directions(const AngleSteps& pan, const AngleSteps& tilt, double jitter, uint32_t seed,
                                     const CaptureNames& names = {});

}  // namespace pv
