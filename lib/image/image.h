// polyview image: the in-memory frame every path produces (renderer readback, compositing) and
// every writer consumes. Plain data, top row first.
#pragma once

#include <vector>

namespace pv {

enum class ImageFormat { Png, Exr };

struct Image {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;   // width*height*4, linear RGB premultiplied by alpha (coverage)
  std::vector<float> depth;  // width*height view depth (world units along the view axis), or empty
};

}  // namespace pv
