// polyview eval: how close a novel view is to the truth: the error of two views of an object over
// the pixels either one covers, in the sRGB-encoded colour a viewer sees over black, and alpha.
#pragma once

#include "image/image.h"

namespace pv {

struct ViewError {
  long long pixels = 0;  // where either image's alpha > 0
  double rmse = 0.0;     // over those pixels and the 4 channels (sRGB-encoded premultiplied RGB, alpha), 0..1
  double psnr = 0.0;     // dB, peak 1; infinite for identical views
};

// Throws InputError when the sizes differ.
ViewError compare_views(const Image& a, const Image& b);

}  // namespace pv
