// Harness: an image file read as polyview reads panoramas, OM views and golden references:
// the header (read_image_header), then the pixels (read_image), through the OIIO module. The
// first byte picks the extension (.png .exr .hdr .jpg); the rest is the file.

#include "core/error.h"
#include "fuzz_entry.h"
#include "image/oiio_module.h"

namespace pv::fuzz {

void feed_image(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return;
  constexpr const char* kExtensions[] = {".png", ".exr", ".hdr", ".jpg"};
  const auto path = write_input_file(std::string("image") + kExtensions[data[0] % 4], data + 1, size - 1);
  try {
    read_image_header(path);
    read_image(path);
  } catch (const InputError&) {
  }
}

}  // namespace pv::fuzz

PV_FUZZ_TARGET(pv::fuzz::feed_image)
