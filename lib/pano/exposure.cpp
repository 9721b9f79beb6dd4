#include "pano/exposure.h"

#include <cmath>

namespace pv {

void apply_exposure(Image& image, double ev) {
  if (ev == 0.0) return;
  const float scale = static_cast<float>(std::exp2(ev));
  for (size_t i = 0; i < image.rgba.size(); i += 4)
    for (size_t c = 0; c < 3; ++c) image.rgba[i + c] *= scale;
}

}  // namespace pv
