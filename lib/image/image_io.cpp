#include "image/image_io.h"
#include "image/oiio_module.h"
#include "image/srgb.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <cmath>
#include <system_error>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/version.h"

namespace pv::oiio_module {
namespace {

// 8-bit sRGB codes through a table over linear [0, 1] in 2^16 steps: within 0.05 of the exact
// code even in the darks (slope 12.92), and much faster than pow() per channel.
uint8_t srgb8(float linear) {
  static const std::vector<uint8_t> table = [] {
    std::vector<uint8_t> t(65536);
    for (size_t i = 0; i < t.size(); ++i)
      t[i] = static_cast<uint8_t>(std::lround(255.0f * linear_to_srgb(static_cast<float>(i) / 65535.0f)));
    return t;
  }();
  return table[static_cast<size_t>(linear * 65535.0f + 0.5f)];
}

uint16_t srgb16(float linear) { return static_cast<uint16_t>(std::lround(65535.0f * linear_to_srgb(linear))); }

// Clamps to [0, 1], taking NaN to 0 (std::clamp would pass it through to a table index).
float unit_interval(float v) { return v > 0.0f ? std::min(v, 1.0f) : 0.0f; }

// PNG pixels as integer codes: un-premultiply in linear light, encode sRGB; alpha stays linear.
template <typename Code, Code (*encode)(float)>
std::vector<Code> png_pixels(const Image& image) {
  constexpr float kMax = static_cast<float>(std::numeric_limits<Code>::max());
  std::vector<Code> out(image.rgba.size());
  for (size_t i = 0; i < image.rgba.size(); i += 4) {
    const float a = unit_interval(image.rgba[i + 3]);
    const float inverse_alpha = a > 0.0f ? 1.0f / a : 0.0f;
    for (int c = 0; c < 3; ++c) out[i + c] = encode(unit_interval(image.rgba[i + c] * inverse_alpha));
    out[i + 3] = static_cast<Code>(std::lround(a * kMax));
  }
  return out;
}

// EXR pixels: R G B A (+ Z) (+ the extra channels) interleaved.
std::vector<float> exr_pixels(const Image& image, int channels) {
  if (channels == 4) return image.rgba;
  const size_t n = static_cast<size_t>(image.width) * image.height, stride = static_cast<size_t>(channels);
  std::vector<float> out(n * stride);
  for (size_t p = 0; p < n; ++p) {
    std::copy_n(&image.rgba[p * 4], 4, &out[p * stride]);
    size_t c = 4;
    if (!image.depth.empty()) out[p * stride + c++] = image.depth[p];
    for (const ImageChannel& extra : image.channels) out[p * stride + c++] = extra.values[p];
  }
  return out;
}

// 16 numbers, column-major, exactly round-trippable.
std::string matrix_text(const glm::mat4& m) {
  std::string out;
  char number[32];
  for (int i = 0; i < 16; ++i) {
    std::snprintf(number, sizeof(number), "%s%.9g", i ? " " : "", m[i / 4][i % 4]);
    out += number;
  }
  return out;
}

OIIO::ImageSpec make_spec(const Image& image, ImageFormat format, int bit_depth, const ImageMetadata& m) {
  const bool exr = format == ImageFormat::Exr;
  const size_t pixels = static_cast<size_t>(image.width) * image.height;
  for (const ImageChannel& extra : image.channels)
    if (extra.values.size() != pixels) throw RuntimeFailure("image channel " + extra.name + " has the wrong size");
  const int channels = !exr ? 4 : 4 + (image.depth.empty() ? 0 : 1) + static_cast<int>(image.channels.size());
  const OIIO::TypeDesc type = !exr ? (bit_depth == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8)
                                   : (bit_depth == 32 ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::HALF);
  OIIO::ImageSpec spec(image.width, image.height, channels, type);
  spec.channelnames = {"R", "G", "B", "A"};
  if (exr && !image.depth.empty()) {
    spec.channelnames.push_back("Z");
    spec.z_channel = 4;
  }
  if (exr)
    for (const ImageChannel& extra : image.channels) spec.channelnames.push_back(extra.name);
  spec.alpha_channel = 3;
  spec.attribute("Software", std::string("polyview ") + kPolyviewVersion);
  spec.attribute("DateTime", "");  // an empty value stops OpenEXR stamping the time: same inputs, same bytes
  spec.attribute("polyview:version", kPolyviewVersion);
  spec.attribute("polyview:scene_hash", m.scene_hash);
  for (const auto& [key, value] : m.extra) spec.attribute("polyview:" + key, value);
  // EXR's standard matrix attributes (Imath's row-vector layout equals GLM's column-major memory);
  // PNG keeps only text, so every format also gets them as 16 numbers in "polyview:" text.
  spec.attribute("worldtocamera", OIIO::TypeMatrix, &m.world_to_camera[0][0]);
  spec.attribute("worldToNDC", OIIO::TypeMatrix, &m.world_to_ndc[0][0]);
  spec.attribute("polyview:world_to_camera", matrix_text(m.world_to_camera));
  spec.attribute("polyview:world_to_ndc", matrix_text(m.world_to_ndc));
  if (exr) {
    spec.attribute("compression", "zip");
    spec.attribute("oiio:ColorSpace", "Linear");
  } else {
    spec.attribute("oiio:ColorSpace", "sRGB");
    spec.attribute("oiio:UnassociatedAlpha", 1);  // we un-premultiplied already
    // Measured on a 1080p frame (docs/BENCHMARKS.md): the "up" filter at level 4 writes in 70% of
    // the time of libpng's adaptive default and gives a slightly smaller file.
    spec.attribute("png:compressionLevel", 4);
    spec.attribute("png:filter", 32);  // PNG_FILTER_UP
  }
  return spec;
}

}  // namespace

void oiio_write_image(const Image& image, const std::filesystem::path& path, ImageFormat format, int bit_depth,
                      const ImageMetadata& metadata) {
  const OIIO::ImageSpec spec = make_spec(image, format, bit_depth, metadata);
  // Pixels in the file's own type where we encode them (PNG), else floats for OIIO to convert.
  std::vector<float> floats;
  std::vector<uint8_t> codes8;
  std::vector<uint16_t> codes16;
  const void* pixels = nullptr;
  OIIO::TypeDesc pixel_type = OIIO::TypeDesc::FLOAT;
  if (format == ImageFormat::Exr) {
    floats = exr_pixels(image, spec.nchannels);
    pixels = floats.data();
  } else if (bit_depth == 16) {
    codes16 = png_pixels<uint16_t, srgb16>(image);
    pixels = codes16.data();
    pixel_type = OIIO::TypeDesc::UINT16;
  } else {
    codes8 = png_pixels<uint8_t, srgb8>(image);
    pixels = codes8.data();
    pixel_type = OIIO::TypeDesc::UINT8;
  }
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  if (ec) throw RuntimeFailure(path.string() + ": cannot create the output folder: " + ec.message());
  // Encoded in memory, then written with every write checked: OIIO's PNG writer does not report
  // a failed write (a full disk), which would leave a cut file in place of the image.
  std::vector<unsigned char> encoded;
  OIIO::Filesystem::IOVecOutput memory(encoded);
  auto out = OIIO::ImageOutput::create(format == ImageFormat::Exr ? "openexr" : "png");
  if (!out) throw RuntimeFailure(path.string() + ": no OpenImageIO writer: " + one_line(OIIO::geterror()));
  bool ok = out->set_ioproxy(&memory) && out->open(path.string(), spec) && out->write_image(pixel_type, pixels);
  ok = out->close() && ok;
  if (!ok) throw RuntimeFailure(path.string() + ": cannot encode the image: " + one_line(out->geterror()));
  write_bytes_atomically(path, {reinterpret_cast<const char*>(encoded.data()), encoded.size()}, "the image");
}

}  // namespace pv::oiio_module
