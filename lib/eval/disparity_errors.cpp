// polyview ibr: bad-pixel counts of a disparity map (see disparity_errors.h).
#include "eval/disparity_errors.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace pv {

DisparityErrors measure_disparity(const std::vector<float>& estimate, const std::vector<float>& truth, int width,
                                  int first_column) {
  if (width <= 0 || estimate.size() != truth.size() || truth.size() % size_t(width) != 0)
    throw InputError("", "disparity",
                     "estimate has " + std::to_string(estimate.size()) + " values, truth " +
                         std::to_string(truth.size()) + "; expected the same width*height (width " +
                         std::to_string(width) + ")");
  DisparityErrors e;
  for (size_t i = 0; i < truth.size(); ++i) {
    if (truth[i] <= 0.0f || int(i % size_t(width)) < first_column) continue;
    ++e.known;
    const bool have = std::isfinite(estimate[i]);
    const double err = have ? std::abs(double(estimate[i]) - double(truth[i])) : HUGE_VAL;
    e.over_1px += err > 1.0;
    e.over_2px += err > 2.0;
    e.estimated += have;
    e.estimated_over_1px += have && err > 1.0;
  }
  return e;
}

}  // namespace pv
