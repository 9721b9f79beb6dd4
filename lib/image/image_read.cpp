// Reading an image file back into pv::Image: linear, premultiplied RGBA (+ Z), whatever the file's
// encoding. Used by the golden report (EXR shown as PNG), the contact sheet and object movies; and
// reading only its header, to check a file before trusting it.
#include "image/image_io.h"
#include "image/image_read.h"
#include "image/oiio_module.h"
#include "image/oiio_module_stderr.h"
#include "image/srgb.h"

#include <algorithm>
#include <string>

#include <OpenImageIO/imageio.h>

#include "core/error.h"
#include "core/input_file.h"

namespace pv::oiio_module {
namespace {

// Where each of R, G, B, A, Z comes from in the file's channels (-1 = none).
struct ChannelMap {
  int rgb[3] = {-1, -1, -1};
  int alpha = -1, depth = -1;
};

ChannelMap map_channels(const OIIO::ImageSpec& spec) {
  ChannelMap m;
  for (int c = 0; c < spec.nchannels; ++c) {
    const std::string& name = spec.channelnames[static_cast<size_t>(c)];
    if (name == "R")
      m.rgb[0] = c;
    else if (name == "G")
      m.rgb[1] = c;
    else if (name == "B")
      m.rgb[2] = c;
    else if (name == "A")
      m.alpha = c;
    else if (name == "Z")
      m.depth = c;
  }
  if (m.rgb[0] >= 0 && m.rgb[1] >= 0 && m.rgb[2] >= 0) return m;
  // No RGB names: grey, grey + alpha, RGB, RGBA by position.
  const bool grey = spec.nchannels <= 2;
  for (int i = 0; i < 3; ++i) m.rgb[i] = grey ? 0 : i;
  m.alpha = spec.nchannels == 2 ? 1 : spec.nchannels >= 4 ? 3 : -1;
  return m;
}

// OpenImageIO's reason (libpng's and OpenEXR's own messages, often several lines) on one line.
std::string cannot_read(const std::string& reason) {
  return "cannot read the image: " + one_line(reason) + "; expected a whole PNG, EXR or other image file";
}

}  // namespace

ImageHeader oiio_read_image_header(const std::filesystem::path& path, long long max_pixels) {
  require_regular_file(path, "an image file");
  const LibraryStderr quiet;  // libpng's own "libpng error:" lines: the message has their reason
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw InputError(path.string(), "header", cannot_read(OIIO::geterror()));
  const OIIO::ImageSpec& spec = in->spec();
  if (const std::string why = image_size_problem(spec.width, spec.height, max_pixels); !why.empty())
    throw InputError(path.string(), "header", why);
  ImageHeader header{spec.width, spec.height, spec.nchannels, spec.alpha_channel >= 0 || map_channels(spec).alpha >= 0,
                     in->format_name()};
  in->close();
  return header;
}

Image oiio_read_image(const std::filesystem::path& path, long long max_pixels) {
  require_regular_file(path, "an image file");
  const LibraryStderr quiet;
  // Straight alpha as stored: polyview decodes sRGB before premultiplying, in linear light.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path.string(), &config);
  if (!in) throw InputError(path.string(), "header", cannot_read(OIIO::geterror()));
  const OIIO::ImageSpec spec = in->spec();
  // The claimed size is checked before the pixels are allocated (a 66-byte PNG can claim 10^10).
  if (const std::string why = image_size_problem(spec.width, spec.height, max_pixels); !why.empty())
    throw InputError(path.string(), "header", why);
  std::vector<float> pixels(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()))
    throw InputError(path.string(), "pixel data", cannot_read(in->geterror()));
  const bool encoded = !spec.format.is_floating_point();  // 8/16-bit: sRGB codes, straight alpha
  const ChannelMap m = map_channels(spec);
  Image image;
  image.width = spec.width;
  image.height = spec.height;
  const size_t n = static_cast<size_t>(spec.width) * spec.height, stride = static_cast<size_t>(spec.nchannels);
  image.rgba.resize(n * 4);
  if (m.depth >= 0) image.depth.resize(n);
  for (size_t p = 0; p < n; ++p) {
    const float* src = &pixels[p * stride];
    float* dst = &image.rgba[p * 4];
    const float a = m.alpha >= 0 ? src[m.alpha] : 1.0f;
    for (int c = 0; c < 3; ++c) {
      const float v = src[m.rgb[c]];
      dst[c] = encoded ? srgb_to_linear(std::clamp(v, 0.0f, 1.0f)) * a : v;
    }
    dst[3] = a;
    if (m.depth >= 0) image.depth[p] = src[m.depth];
  }
  // Named channels other than R G B A Z (e.g. the t-DBVM cache's inverse depths) come along.
  for (int c = 0; c < spec.nchannels; ++c) {
    const std::string& name = spec.channelnames[static_cast<size_t>(c)];
    if (name.empty() || name == "R" || name == "G" || name == "B" || name == "A" || name == "Z") continue;
    if (c == m.rgb[0] || c == m.rgb[1] || c == m.rgb[2] || c == m.alpha) continue;  // taken by position
    ImageChannel extra{name, std::vector<float>(n)};
    for (size_t p = 0; p < n; ++p) extra.values[p] = pixels[p * stride + static_cast<size_t>(c)];
    image.channels.push_back(std::move(extra));
  }
  return image;
}

}  // namespace pv::oiio_module
