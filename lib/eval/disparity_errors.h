// polyview eval: bad-pixel counts of a disparity map against a ground truth (Middlebury's
// measure), for the benchmark and the tests.
#pragma once

#include <vector>

namespace pv {

struct DisparityErrors {
  long known = 0;               // pixels with a truth (truth > 0) from first_column on
  long estimated = 0;           // of those, pixels with an estimate (not NaN)
  long over_1px = 0;            // |estimate - truth| > 1 px; a missing estimate counts as bad
  long over_2px = 0;            // the same at 2 px
  long estimated_over_1px = 0;  // > 1 px among the estimated ones
};

// Counts over the pixels of columns >= first_column. `estimate` and `truth` hold width*height
// disparities, pixels, top row first; truth 0 = unknown. Throws InputError on a size mismatch.
DisparityErrors measure_disparity(const std::vector<float>& estimate, const std::vector<float>& truth, int width,
                                  int first_column = 0);

// Percent of part in whole (0 when whole is 0).
inline double percent(long part, long whole) { return whole > 0 ? 100.0 * double(part) / double(whole) : 0.0; }

}  // namespace pv
