// The degenerate-click checks of solve_srf, in view pixels: before any ray is cast, so the
// message can name the clicked points the user sees.
#include "pano/srf_clicks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "pano/srf.h"

namespace pv {
namespace {

constexpr double kPixelTolerance = 1.0;  // closer than this is "the same point" / "on one line"

std::string point_text(const char* name, const glm::dvec2& p) {
  char s[80];
  std::snprintf(s, sizeof(s), "%s (%g, %g)", name, p.x, p.y);
  return s;
}

// The smallest height of triangle abc: how far the farthest-off point is from the line through
// the other two.
double smallest_height(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  const double twice_area = std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  const double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
  return twice_area / longest;
}

}  // namespace

void check_srf_clicks(const PinholeCamera& camera, const SrfClicks& clicks, const std::string& source) {
  const glm::dvec2 points[4] = {clicks.o, clicks.x, clicks.y, clicks.z};
  const char* names[4] = {"O", "X", "Y", "Z"};
  for (int i = 0; i < 4; ++i) {
    const glm::dvec2 p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || p.x < -0.5 || p.y < -0.5 || p.x > camera.width - 0.5 ||
        p.y > camera.height - 0.5)
      throw InputError(source, names[i],
                       point_text(names[i], p) + " is outside the " + std::to_string(camera.width) + "x" +
                           std::to_string(camera.height) + " view; expected a pixel of the view");
  }
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (glm::length(points[i] - points[j]) < kPixelTolerance)
        throw InputError(source, std::string(names[i]) + names[j],
                         "repeated point: " + point_text(names[i], points[i]) + " and " +
                             point_text(names[j], points[j]) +
                             " are less than a pixel apart; expected four distinct vertices of the cuboid");
  const int faces[3][2] = {{1, 2}, {1, 3}, {2, 3}};  // with O: the faces OXY, OXZ, OYZ
  for (const auto& f : faces) {
    const glm::dvec2 a = points[f[0]], b = points[f[1]];
    const double h = smallest_height(clicks.o, a, b);
    if (h < kPixelTolerance) {
      char s[64];
      std::snprintf(s, sizeof(s), "%.2g", h);
      const std::string face = std::string("O") + names[f[0]] + names[f[1]];
      throw InputError(source, face,
                       "collinear points: O, " + std::string(names[f[0]]) + " and " + names[f[1]] +
                           " lie on one line (within " + s + " pixel), so the face " + face +
                           " would be seen edge-on and its edges' directions are undetermined; expected "
                           "O and the three edge ends in general position");
    }
  }
}

}  // namespace pv
