#include "ibr/captured_range.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

namespace pv {
namespace {

constexpr double kPoleTilt = 90.0 - 1e-9;  // a view this close to a pole has no pan

// (a - b) taken into [0, 360).
double degrees_after(double a, double b) {
  double d = std::fmod(a - b, 360.0);
  return d < 0.0 ? d + 360.0 : d;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", std::abs(v) < 5e-7 ? 0.0 : v);
  return text;
}

}  // namespace

CapturedRange captured_range(const std::vector<PanTilt>& directions) {
  CapturedRange range;
  if (directions.empty()) return range;
  range.tilt_min = 90.0;
  range.tilt_max = -90.0;
  std::vector<double> pans;
  for (const PanTilt& d : directions) {
    range.tilt_min = std::min(range.tilt_min, d.tilt);
    range.tilt_max = std::max(range.tilt_max, d.tilt);
    if (std::abs(d.tilt) < kPoleTilt) pans.push_back(pan_tilt_of(pan_tilt_direction(d.pan, 0.0)).pan);
  }
  std::sort(pans.begin(), pans.end());
  pans.erase(std::unique(pans.begin(), pans.end()), pans.end());
  if (pans.size() < 2) {  // one meridian, or poles only
    range.pan_start = pans.empty() ? 0.0 : pans[0];
    range.pan_span = pans.empty() ? 360.0 : 0.0;
    return range;
  }
  // Gap i runs from pans[i] the way pan increases to the next pan.
  std::vector<double> gaps(pans.size());
  for (size_t i = 0; i < pans.size(); ++i) gaps[i] = degrees_after(pans[(i + 1) % pans.size()], pans[i]);
  const size_t widest = static_cast<size_t>(std::max_element(gaps.begin(), gaps.end()) - gaps.begin());
  std::vector<double> sorted = gaps;
  std::sort(sorted.begin(), sorted.end(), std::greater<>());
  if (sorted[0] < 1.5 * sorted[1]) return range;  // no gap stands out: the whole circle
  range.pan_start = pans[(widest + 1) % pans.size()];
  range.pan_span = 360.0 - gaps[widest];
  return range;
}

bool in_captured_range(const CapturedRange& range, const glm::dvec3& direction, double tolerance) {
  const PanTilt d = pan_tilt_of(direction);
  if (d.tilt < range.tilt_min - tolerance || d.tilt > range.tilt_max + tolerance) return false;
  if (range.full_pan() || std::abs(d.tilt) >= kPoleTilt) return true;
  // Degrees past the start the way pan increases, with the tolerance before the start counted as -tol.
  const double past = degrees_after(d.pan, range.pan_start - tolerance) - tolerance;
  return past <= range.pan_span + tolerance;
}

std::string describe_range(const CapturedRange& range) {
  const std::string pan = range.full_pan()
                              ? "pan all round"
                              : "pan " + number(range.pan_start) + ".." +
                                    number(pan_tilt_of(pan_tilt_direction(range.pan_start + range.pan_span, 0.0)).pan) +
                                    " (pan increasing)";
  return pan + ", tilt " + number(range.tilt_min) + ".." + number(range.tilt_max);
}

}  // namespace pv
