// polyview pano: exposure for 8/16-bit output of HDR panoramas. The writer then clamps to [0, 1]
// and sRGB-encodes (image_io.h), so a view's PNG is sRGB(clamp(2^EV x radiance)).
#pragma once

#include "image/image.h"

namespace pv {

// Scales the premultiplied RGB of every pixel by 2^ev (alpha unchanged).
void apply_exposure(Image& image, double ev);

}  // namespace pv
