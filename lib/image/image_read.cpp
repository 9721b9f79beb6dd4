// Reading an image file back into pv::Image: linear, premultiplied RGBA (+ Z), whatever the file's
// encoding. Used by the golden report (EXR shown as PNG), the contact sheet and object movies; and
// reading only its header, to check a file before trusting it.
//
// Memory: the file's claims are checked first (image_claims.h), then the pixels are decoded in
// strips of rows into the result, which grows as they arrive: a file that claims more than it
// holds fails after what it holds, not after the claimed size was allocated, and a full-size
// copy in the file's channel layout is never held beside the result.
#include "image/image_claims.h"
#include "image/image_io.h"
#include "image/image_read.h"
#include "image/oiio_module.h"
#include "image/oiio_module_stderr.h"
#include "image/srgb.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <OpenImageIO/imageio.h>

#include "core/error.h"
#include "core/input_file.h"
#include "core/resource_limits.h"

namespace pv::oiio_module {
namespace {

// The most channels a file may have: polyview's own have R G B A Z, up to 16 Singh weights and
// the dominant camera; each extra channel is another width x height floats.
constexpr int kMaxChannels = 64;
constexpr std::size_t kStripBytes = 16 << 20;  // decoded per read call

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

// Named channels other than R G B A Z (e.g. the t-DBVM cache's inverse depths) come along.
std::vector<int> extra_channels(const OIIO::ImageSpec& spec, const ChannelMap& m) {
  std::vector<int> extra;
  for (int c = 0; c < spec.nchannels; ++c) {
    const std::string& name = spec.channelnames[static_cast<size_t>(c)];
    if (name.empty() || name == "R" || name == "G" || name == "B" || name == "A" || name == "Z") continue;
    if (c == m.rgb[0] || c == m.rgb[1] || c == m.rgb[2] || c == m.alpha) continue;  // taken by position
    extra.push_back(c);
  }
  return extra;
}

// An open file whose header has passed: its claims, its size against max_pixels, a flat 2-D
// image of a bounded channel count.
struct OpenedImage {
  std::unique_ptr<OIIO::ImageInput> in;
  OIIO::ImageSpec spec;
};

OpenedImage open_checked(const std::filesystem::path& path, long long max_pixels, bool straight_alpha) {
  check_image_claims(path, max_pixels);
  OIIO::ImageSpec config;
  // Straight alpha as stored: polyview decodes sRGB before premultiplying, in linear light.
  if (straight_alpha) config.attribute("oiio:UnassociatedAlpha", 1);
  OpenedImage o{OIIO::ImageInput::open(path.string(), &config), {}};
  if (!o.in) throw InputError(path.string(), "header", cannot_read(OIIO::geterror()));
  o.spec = o.in->spec();
  // The claimed size is checked before the pixels are allocated (a 66-byte PNG can claim 10^10).
  if (const std::string why = image_size_problem(o.spec.width, o.spec.height, max_pixels); !why.empty())
    throw InputError(path.string(), "header", why);
  if (o.spec.depth > 1 || o.spec.deep || o.spec.nchannels < 1 || o.spec.nchannels > kMaxChannels)
    throw InputError(path.string(), "header",
                     "a " + std::string(o.spec.deep ? "deep " : "") + "image of depth " + std::to_string(o.spec.depth) +
                         " with " + std::to_string(o.spec.nchannels) + " channels; expected a flat 2-D image of 1 to " +
                         std::to_string(kMaxChannels) + " channels");
  return o;
}

// Decodes the rows in strips, calling take(first_row, rows, values) with nchannels floats a pixel.
template <class Take>
void read_strips(OpenedImage& o, const std::filesystem::path& path, Take take) {
  const OIIO::ImageSpec& s = o.spec;
  const std::size_t row_values = static_cast<std::size_t>(s.width) * static_cast<std::size_t>(s.nchannels);
  int rows = static_cast<int>(std::clamp<std::size_t>(kStripBytes / (row_values * sizeof(float)), 1, 4096));
  if (s.tile_height > 0) rows = (rows + s.tile_height - 1) / s.tile_height * s.tile_height;  // whole tile rows
  std::vector<float> strip(static_cast<std::size_t>(std::min(rows, s.height)) * row_values);
  for (int y = 0; y < s.height; y += rows) {
    const int n = std::min(rows, s.height - y);
    const bool ok = s.tile_width > 0 ? o.in->read_tiles(0, 0, s.x, s.x + s.width, s.y + y, s.y + y + n, s.z, s.z + 1, 0,
                                                        s.nchannels, OIIO::TypeDesc::FLOAT, strip.data())
                                     : o.in->read_scanlines(0, 0, s.y + y, s.y + y + n, s.z, 0, s.nchannels,
                                                            OIIO::TypeDesc::FLOAT, strip.data());
    if (!ok) throw InputError(path.string(), "pixel data", cannot_read(o.in->geterror()));
    take(y, n, strip.data());
  }
}

// One pixel of the file as linear premultiplied RGBA.
void to_rgba(const float* src, const ChannelMap& m, bool encoded, float* dst) {
  const float a = m.alpha >= 0 ? src[m.alpha] : 1.0f;
  for (int c = 0; c < 3; ++c) {
    const float v = src[m.rgb[c]];
    dst[c] = encoded ? srgb_to_linear(std::clamp(v, 0.0f, 1.0f)) * a : v;
  }
  dst[3] = a;
}

Image read_full(const std::filesystem::path& path, long long max_pixels) {
  OpenedImage o = open_checked(path, max_pixels, true);
  const OIIO::ImageSpec& spec = o.spec;
  const bool encoded = !spec.format.is_floating_point();  // 8/16-bit: sRGB codes, straight alpha
  const ChannelMap m = map_channels(spec);
  const std::vector<int> extra = extra_channels(spec, m);
  const size_t n = static_cast<size_t>(spec.width) * spec.height, stride = static_cast<size_t>(spec.nchannels);
  Image image;
  image.width = spec.width;
  image.height = spec.height;
  // Reserved, not filled: pages are touched only as rows arrive.
  image.rgba.reserve(n * 4);
  if (m.depth >= 0) image.depth.reserve(n);
  for (int c : extra) {
    image.channels.push_back({spec.channelnames[static_cast<size_t>(c)], {}});
    image.channels.back().values.reserve(n);
  }
  read_strips(o, path, [&](int, int rows, const float* values) {
    const size_t count = static_cast<size_t>(rows) * static_cast<size_t>(spec.width);
    const size_t at = image.rgba.size() / 4;
    image.rgba.resize((at + count) * 4);
    for (size_t p = 0; p < count; ++p) to_rgba(values + p * stride, m, encoded, &image.rgba[(at + p) * 4]);
    if (m.depth >= 0)
      for (size_t p = 0; p < count; ++p) image.depth.push_back(values[p * stride + static_cast<size_t>(m.depth)]);
    for (size_t e = 0; e < extra.size(); ++e)
      for (size_t p = 0; p < count; ++p)
        image.channels[e].values.push_back(values[p * stride + static_cast<size_t>(extra[e])]);
  });
  return image;
}

// How source cells 0..src-1 spread over dst <= src output cells of equal size: each source cell
// overlaps output cell `first` by `w_first` and the next by `w_second` (in output cells, so the
// weights into each output cell sum to 1: an area average).
struct AreaSpan {
  int first = 0;
  float w_first = 0.0f, w_second = 0.0f;
};

std::vector<AreaSpan> area_spans(int src, int dst) {
  std::vector<AreaSpan> spans(static_cast<size_t>(src));
  const double scale = static_cast<double>(dst) / src;
  for (int j = 0; j < src; ++j) {
    const double a = j * scale, b = (j + 1) * scale;
    const int i = std::min(static_cast<int>(std::floor(a)), dst - 1);
    AreaSpan& s = spans[static_cast<size_t>(j)];
    s.first = i;
    if (b <= i + 1 || i + 1 >= dst) {
      s.w_first = static_cast<float>(std::min(b, static_cast<double>(dst)) - a);
    } else {
      s.w_first = static_cast<float>(i + 1 - a);
      s.w_second = static_cast<float>(b - (i + 1));
    }
  }
  return spans;
}

Image read_fitted(const std::filesystem::path& path, long long max_pixels, int max_width, int max_height) {
  OpenedImage o = open_checked(path, max_pixels, true);
  const OIIO::ImageSpec& spec = o.spec;
  if (spec.width <= max_width && spec.height <= max_height) {
    o.in->close();
    return read_full(path, max_pixels);
  }
  // The largest size within the bounds with the file's aspect.
  const double fit =
      std::min(static_cast<double>(max_width) / spec.width, static_cast<double>(max_height) / spec.height);
  Image image;
  image.width = std::max(1, static_cast<int>(std::lround(spec.width * fit)));
  image.height = std::max(1, static_cast<int>(std::lround(spec.height * fit)));
  image.rgba.assign(static_cast<size_t>(image.width) * image.height * 4, 0.0f);
  const std::vector<AreaSpan> columns = area_spans(spec.width, image.width),
                              rows = area_spans(spec.height, image.height);
  const bool encoded = !spec.format.is_floating_point();
  const ChannelMap m = map_channels(spec);
  const size_t stride = static_cast<size_t>(spec.nchannels), out_row = static_cast<size_t>(image.width) * 4;
  std::vector<float> row(out_row);
  read_strips(o, path, [&](int first_row, int count, const float* values) {
    for (int r = 0; r < count; ++r) {
      // Across: the source row into output columns; down: that row into one or two output rows.
      std::fill(row.begin(), row.end(), 0.0f);
      for (int x = 0; x < spec.width; ++x) {
        float px[4];
        to_rgba(values + (static_cast<size_t>(r) * spec.width + x) * stride, m, encoded, px);
        const AreaSpan& c = columns[static_cast<size_t>(x)];
        for (int k = 0; k < 4; ++k) {
          row[static_cast<size_t>(c.first) * 4 + k] += c.w_first * px[k];
          if (c.w_second > 0.0f) row[static_cast<size_t>(c.first + 1) * 4 + k] += c.w_second * px[k];
        }
      }
      const AreaSpan& v = rows[static_cast<size_t>(first_row + r)];
      float* out = &image.rgba[static_cast<size_t>(v.first) * out_row];
      for (size_t k = 0; k < out_row; ++k) out[k] += v.w_first * row[k];
      if (v.w_second > 0.0f)
        for (size_t k = 0; k < out_row; ++k) out[out_row + k] += v.w_second * row[k];
    }
  });
  return image;
}

}  // namespace

ImageHeader oiio_read_image_header(const std::filesystem::path& path, long long max_pixels) {
  require_regular_file(path, "an image file");
  const LibraryStderr quiet;
  return reading_within_memory(path.string(), "the image header", [&] {
    OpenedImage o = open_checked(path, max_pixels, false);
    ImageHeader header{o.spec.width, o.spec.height, o.spec.nchannels,
                       o.spec.alpha_channel >= 0 || map_channels(o.spec).alpha >= 0, o.in->format_name()};
    o.in->close();
    return header;
  });
}

Image oiio_read_image(const std::filesystem::path& path, long long max_pixels) {
  require_regular_file(path, "an image file");
  const LibraryStderr quiet;  // libpng's own "libpng error:" lines: the message has their reason
  return reading_within_memory(path.string(), "the image", [&] { return read_full(path, max_pixels); });
}

Image oiio_read_image_fitted(const std::filesystem::path& path, long long max_pixels, int max_width, int max_height) {
  require_regular_file(path, "an image file");
  const LibraryStderr quiet;  // libpng's own "libpng error:" lines: the message has their reason
  return reading_within_memory(path.string(), "the image",
                               [&] { return read_fitted(path, max_pixels, max_width, max_height); });
}

}  // namespace pv::oiio_module
