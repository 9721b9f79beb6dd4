// polyview eval: the structural similarity (SSIM, Wang et al. 2004) of two views
// of an object, averaged over the pixels either one covers: the luma of the
// sRGB-encoded colour over black.
#pragma once

#include "image/image.h"

namespace pv {

// Mean SSIM (11x11 Gaussian windows, sigma 1.5, C1 = (0.01)^2, C2 = (0.03)^2
// for values 0..1) over the union of the two masks (alpha > 0); 1 for identical
// views, and 1 when neither has an object. Throws InputError when the sizes
// differ.
double view_ssim(const Image& a, const Image& b);

}  // namespace pv
