// polyview image: the sRGB transfer function (IEC 61966-2-1) used to encode 8/16-bit output and decode it.
#pragma once

#include <cmath>

namespace pv {

// Linear -> sRGB-encoded, for values in [0, 1].
inline float linear_to_srgb(float v) {
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

// sRGB-encoded -> linear, for values in [0, 1].
inline float srgb_to_linear(float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); }

}  // namespace pv
