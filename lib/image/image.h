// polyview image: the in-memory frame every path produces (renderer readback, compositing) and
// every writer consumes. Plain data, top row first.
#pragma once

#include <string>
#include <vector>

namespace pv {

enum class ImageFormat { Png, Exr };
inline constexpr const char* kImageFormatNames[] = {"png", "exr"};
constexpr const auto& enum_names(ImageFormat) { return kImageFormatNames; }

// A named extra channel of an image, one value per pixel, top row first.
struct ImageChannel {
  std::string name;           // EXR channel name, e.g. "singh.w0"
  std::vector<float> values;  // width*height
};

struct Image {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;             // width*height*4, linear RGB premultiplied by alpha (coverage)
  std::vector<float> depth;            // width*height view depth (world units along the view axis), or empty
  std::vector<ImageChannel> channels;  // extra channels (EXR only), e.g. Singh's camera weights
};

}  // namespace pv
