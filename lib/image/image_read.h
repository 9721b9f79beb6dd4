// polyview image: reading only an image file's header (size, channels, alpha) through the image
// module, to check a file before trusting it; read_image (image_io.h) reads the pixels.
#pragma once

#include <filesystem>
#include <string>

#include "image/image_io.h"

namespace pv {

struct ImageHeader {
  int width = 0;
  int height = 0;
  int channels = 0;  // channels in the file
  bool has_alpha =
      false;  // the file has an alpha channel (OIIO's alpha_channel, one named "A", or grey + alpha / a 4th channel)
  std::string format;  // OIIO's format name: "png", "openexr", ...
};

// The header of an image file. Throws InputError (file, "", OIIO's reason) when it cannot be opened.
ImageHeader read_image_header(const std::filesystem::path& path);

}  // namespace pv
