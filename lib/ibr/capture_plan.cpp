#include "ibr/capture_plan.h"

#include <cmath>
#include <cstdlib>
#include <random>
#include <sstream>

#include "core/error.h"
#include "ibr/object_movie.h"

namespace pv {
namespace {

constexpr double kAngleEpsilon = 1e-9;

double parse_number(const std::string& text, const std::string& option, const std::string& whole) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    throw InputError(option, "", "\"" + whole + "\" is not A:B:STEP; expected degrees, e.g. 0:330:30");
  return v;
}

std::vector<double> expand(const AngleSteps& s) {
  std::vector<double> out;
  for (int i = 0;; ++i) {
    const double v = s.first + i * s.step;
    if (v > s.last + kAngleEpsilon || (i > 0 && s.step <= 0.0) || i >= kMaxObjectMovieViews) break;
    out.push_back(v);
  }
  return out;
}

bool same_pan(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 360.0);
  return d < kAngleEpsilon || 360.0 - d < kAngleEpsilon;
}

}  // namespace

AngleSteps parse_angle_steps(const std::string& text, const std::string& option) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ':');) parts.push_back(part);
  if (!text.empty() && text.back() == ':') parts.push_back("");
  AngleSteps s;
  if (parts.size() == 1) {
    s.first = s.last = parse_number(parts[0], option, text);
    return s;
  }
  if (parts.size() != 3)
    throw InputError(option, "", "\"" + text + "\" is not A:B:STEP; expected degrees, e.g. 0:330:30");
  s.first = parse_number(parts[0], option, text);
  s.last = parse_number(parts[1], option, text);
  s.step = parse_number(parts[2], option, text);
  if (!(s.step > 0.0)) throw InputError(option, "", "\"" + text + "\": STEP is not > 0; expected a step > 0");
  if (s.last < s.first)
    throw InputError(option, "", "\"" + text + "\": B is less than A; expected A:B:STEP with B >= A");
  if ((s.last - s.first) / s.step >= kMaxObjectMovieViews)
    throw InputError(
        option, "", "\"" + text + "\" makes too many angles; expected at most " + std::to_string(kMaxObjectMovieViews));
  return s;
}

std::vector<PanTilt> plan_directions(const AngleSteps& pan, const AngleSteps& tilt, double jitter, uint32_t seed,
                                     const CaptureNames& names) {
  std::vector<double> pans;
  for (double p : expand(pan)) {
    bool repeat = false;
    for (double q : pans) repeat = repeat || same_pan(p, q);
    if (!repeat) pans.push_back(p);
  }
  const std::vector<double> tilts = expand(tilt);
  for (double t : tilts)
    if (t < -90.0 - kAngleEpsilon || t > 90.0 + kAngleEpsilon)
      throw InputError(names.tilt, "", "has " + std::to_string(t) + "; expected tilts in [-90, 90]");
  if (static_cast<double>(pans.size()) * tilts.size() > kMaxObjectMovieViews)
    throw InputError(names.pan, "",
                     "with " + names.tilt + " makes more than " + std::to_string(kMaxObjectMovieViews) +
                         " views; expected at most that many");
  if (!(jitter >= 0.0) || !std::isfinite(jitter)) throw InputError(names.jitter, "", "expected degrees >= 0");
  for (const auto& [steps, option] : {std::pair{pan, &names.pan}, std::pair{tilt, &names.tilt}})
    if (steps.step > 0.0 && steps.last > steps.first && jitter >= 0.5 * steps.step)
      throw InputError(names.jitter, "",
                       "is " + std::to_string(jitter) + " degrees; expected less than half of " + *option +
                           "'s step (" + std::to_string(steps.step) + ") so views cannot swap or meet");
  std::vector<PanTilt> out;
  for (double t : tilts) {
    const double clamped = std::max(-90.0, std::min(90.0, t));
    if (std::abs(clamped) >= 90.0) {
      out.push_back({pans.empty() ? 0.0 : pans[0], clamped});
      continue;
    }
    for (double p : pans) out.push_back({p, clamped});
  }
  if (jitter > 0.0) {
    std::mt19937 generator(seed);
    // gen() / 2^32 rather than std::uniform_real_distribution, whose output the standard leaves
    // to each library: the same seed gives the same angles everywhere.
    auto offset = [&] { return jitter * (2.0 * (static_cast<double>(generator()) / 4294967296.0) - 1.0); };
    for (PanTilt& d : out) {
      d.pan += offset();
      d.tilt = std::max(-90.0, std::min(90.0, d.tilt + offset()));
    }
  }
  for (PanTilt& d : out)
    if (std::abs(d.pan) > 360.0) d.pan = std::fmod(d.pan, 360.0);  // the manifest's pans lie in [-360, 360]
  return out;
}

}  // namespace pv
