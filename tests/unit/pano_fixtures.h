// Test helpers for panoramas: a smooth synthetic equirectangular panorama (a function of the
// direction, so continuous across the seam and at the poles), and the interior.exr of Debian's
// blender-data (a hotel room), skipped with a message when the package is absent (a failure
// under CI: required_data.h).
#pragma once

#include <cmath>
#include <filesystem>

#include "pano/dewarped_view.h"
#include "pano/pano_mapping.h"
#include "pano/panorama.h"
#include "required_data.h"

namespace pv_test {

// Linear RGB of the synthetic panorama in direction d (values in about [0.05, 0.95]).
inline glm::dvec3 smooth_color(const glm::dvec3& d) {
  return {0.5 + 0.45 * std::sin(3.0 * d.x + 2.0 * d.z), 0.5 + 0.45 * std::cos(2.5 * d.y - 1.5 * d.x),
          0.5 + 0.4 * d.z * d.x};
}

// Sampled at texel centers (pan = (u - 0.5) 360, tilt = (0.5 - v) 180), opaque.
inline pv::Panorama smooth_panorama(int width, int height) {
  pv::Panorama p;
  p.file = "smooth.exr";
  p.image.width = width;
  p.image.height = height;
  p.image.rgba.resize(static_cast<size_t>(width) * height * 4);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const double pan = ((i + 0.5) / width - 0.5) * 360.0, tilt = (0.5 - (j + 0.5) / height) * 180.0;
      const glm::dvec3 c = smooth_color(pv::pan_tilt_direction(pan, tilt));
      float* px = &p.image.rgba[(static_cast<size_t>(j) * width + i) * 4];
      for (int k = 0; k < 3; ++k) px[k] = static_cast<float>(c[k]);
      px[3] = 1.0f;
    }
  return p;
}

// A dewarped view with a vertical field of view (no focal length in pixels).
inline pv::DewarpedView make_view(double pan, double tilt, double fov, int w, int h) {
  return {pan, tilt, fov, 0.0, w, h};
}

inline const char* kInteriorExr = "/usr/share/blender/datafiles/studiolights/world/interior.exr";

#define PV_REQUIRE_INTERIOR_EXR()                                                                    \
  if (!std::filesystem::exists(pv_test::kInteriorExr))                                               \
  PV_SKIP_UNLESS_REQUIRED(pv_test::kInteriorExr << " is absent: install Debian's blender-data (scripts/setup.sh lists it)")

}  // namespace pv_test
