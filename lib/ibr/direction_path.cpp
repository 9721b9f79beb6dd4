// Direction paths: parsing waypoints and slerping along them by arc length.
#include "ibr/direction_path.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace pv {

std::vector<PanTilt> parse_direction_path(const std::string& text, const std::string& option) {
  std::vector<PanTilt> out;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    PanTilt d;
    char extra = 0;
    if (std::sscanf(item.c_str(), "%lf:%lf%c", &d.pan, &d.tilt, &extra) != 2 || !std::isfinite(d.pan) ||
        !std::isfinite(d.tilt))
      throw InputError(option, "waypoint " + std::to_string(out.size()),
                       "\"" + item + "\" is not PAN:TILT; expected degrees, e.g. 10:20,80:35");
    if (std::abs(d.tilt) > 90.0)
      throw InputError(option, "waypoint " + std::to_string(out.size()),
                       "tilt " + item.substr(item.find(':') + 1) + " is outside [-90, 90]; expected degrees in it");
    out.push_back(d);
    start = comma + 1;
  }
  return out;
}

std::vector<PanTilt> sample_direction_path(const std::vector<PanTilt>& waypoints, int frames,
                                           const std::string& option) {
  if (waypoints.empty()) throw InputError(option, "", "has no waypoints; expected PAN:TILT,...");
  if (frames < 1) throw InputError(option, "", "has no frames; expected at least 1");
  std::vector<glm::dvec3> points;
  std::vector<double> arcs{0.0};  // cumulative arc length at each waypoint, radians
  for (const PanTilt& w : waypoints) points.push_back(pan_tilt_direction(w.pan, w.tilt));
  for (size_t i = 1; i < points.size(); ++i) {
    const double angle = std::acos(std::clamp(glm::dot(points[i - 1], points[i]), -1.0, 1.0));
    if (angle > M_PI - 1e-6)
      throw InputError(option, "waypoints " + std::to_string(i - 1) + " and " + std::to_string(i),
                       "are opposite directions; expected a waypoint between them");
    arcs.push_back(arcs.back() + angle);
  }
  std::vector<PanTilt> out;
  size_t segment = 1;
  for (int f = 0; f < frames; ++f) {
    const double at = frames == 1 ? 0.0 : arcs.back() * f / (frames - 1);
    while (segment + 1 < points.size() && at > arcs[segment]) ++segment;
    if (points.size() == 1) {
      out.push_back(waypoints[0]);
      continue;
    }
    const double length = arcs[segment] - arcs[segment - 1];
    const double u = length > 0.0 ? std::clamp((at - arcs[segment - 1]) / length, 0.0, 1.0) : 0.0;
    const glm::dvec3& a = points[segment - 1];
    const glm::dvec3& b = points[segment];
    // slerp: sin((1-u) L) a + sin(u L) b over sin L
    const glm::dvec3 d =
        length > 1e-12 ? (std::sin((1.0 - u) * length) * a + std::sin(u * length) * b) / std::sin(length) : a;
    PanTilt p = pan_tilt_of(glm::normalize(d));
    // Keep the waypoints' exact angles at the waypoints (pan_tilt_of folds pan
    // into (-180, 180]).
    if (u == 0.0) p = waypoints[segment - 1];
    if (u == 1.0) p = waypoints[segment];
    out.push_back(p);
  }
  return out;
}

}  // namespace pv
