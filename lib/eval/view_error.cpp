// The error of two views of an object inside the union of their masks.
#include "eval/view_error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "image/srgb.h"

namespace pv {

ViewError compare_views(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height || a.rgba.size() != b.rgba.size())
    throw InputError("", "views",
                     "are " + std::to_string(a.width) + "x" + std::to_string(a.height) + " and " +
                         std::to_string(b.width) + "x" + std::to_string(b.height) + "; expected one size");
  auto encoded = [](float v) { return linear_to_srgb(std::clamp(v, 0.0f, 1.0f)); };
  ViewError e;
  double sum = 0.0;
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    if (!(a.rgba[i + 3] > 0.0f) && !(b.rgba[i + 3] > 0.0f)) continue;
    ++e.pixels;
    for (int c = 0; c < 3; ++c) {
      const double d = encoded(a.rgba[i + c]) - encoded(b.rgba[i + c]);
      sum += d * d;
    }
    const double d = a.rgba[i + 3] - b.rgba[i + 3];
    sum += d * d;
  }
  if (e.pixels == 0) return e;
  e.rmse = std::sqrt(sum / (4.0 * static_cast<double>(e.pixels)));
  e.psnr = e.rmse > 0.0 ? -20.0 * std::log10(e.rmse) : std::numeric_limits<double>::infinity();
  return e;
}

}  // namespace pv
