#include "image/compare.h"
#include "image/image_claims.h"
#include "image/oiio_module.h"
#include "image/oiio_module_stderr.h"

#include "core/error.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <optional>
#include <utility>
#include <vector>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/file_name.h"
#include "core/input_file.h"

#include "image/magma.h"
#include "image/srgb.h"
#include "image/ssim.h"

namespace pv::oiio_module {
namespace {

CompareResult failure(CompareVerdict verdict, std::string message) {
  CompareResult r;
  r.verdict = verdict;
  r.message = std::move(message);
  return r;
}

// Reads both files' headers, then their pixels: a claimed size, and whether the two sizes agree,
// are checked before any pixels are allocated. Returns the failure (FileError, DifferentSize)
// when they cannot be compared.
std::optional<CompareResult> read_pair(OIIO::ImageBuf& A, OIIO::ImageBuf& B, const std::string& a, const std::string& b,
                                       long long max_pixels) {
  constexpr const char* kReadable = "; expected an image file OpenImageIO reads (PNG, EXR, ...)";
  for (auto [buf, name] : {std::pair{&A, &a}, std::pair{&B, &b}}) {
    if (const std::string why = not_a_regular_file(*name); !why.empty())
      return failure(CompareVerdict::FileError, *name + ": " + why + "; expected a regular file (an image to compare)");
    try {
      check_image_claims(*name, max_pixels);  // before OpenEXR allocates what a header claims
    } catch (const InputError& e) {
      return failure(CompareVerdict::FileError, e.what());
    }
    if (!buf->init_spec(*name, 0, 0))
      return failure(CompareVerdict::FileError,
                     *name + ": header: cannot read the image: " + one_line(buf->geterror()) + kReadable);
    const std::string why = image_size_problem(buf->spec().width, buf->spec().height, max_pixels);
    if (!why.empty()) return failure(CompareVerdict::FileError, *name + ": header: " + why);
  }
  const OIIO::ImageSpec &sa = A.spec(), &sb = B.spec();
  auto size = [](const OIIO::ImageSpec& s) { return std::to_string(s.width) + "x" + std::to_string(s.height); };
  if (sa.width != sb.width || sa.height != sb.height)
    return failure(CompareVerdict::DifferentSize,
                   a + ": is " + size(sa) + " pixels; expected " + size(sb) + ", the size of " + b);
  if (sa.nchannels != sb.nchannels)
    return failure(CompareVerdict::DifferentSize, a + ": has " + std::to_string(sa.nchannels) + " channels; expected " +
                                                      std::to_string(sb.nchannels) + ", as " + b + " has");
  for (auto [buf, name] : {std::pair{&A, &a}, std::pair{&B, &b}})
    if (!buf->read(0, 0, true, OIIO::TypeDesc::FLOAT))
      return failure(CompareVerdict::FileError, *name + ": pixel data: cannot read the image: " +
                                                    one_line(buf->geterror()) + "; expected a complete image");
  return std::nullopt;
}

// The diff image encoded in memory, then written atomically like every output
// (core/atomic_file.h); "" or why it could not be.
std::string write_diff(const OIIO::ImageBuf& diff, const std::string& path) {
  std::vector<unsigned char> encoded;
  OIIO::Filesystem::IOVecOutput memory(encoded);
  auto out = OIIO::ImageOutput::create(path);
  if (!out) return "no OpenImageIO writer for it: " + one_line(OIIO::geterror()) + "; expected .png or .exr";
  if (!out->supports("ioproxy")) return "its format cannot be written to memory; expected .png or .exr";
  bool ok = out->set_ioproxy(&memory) && out->open(path, diff.spec()) && diff.write(out.get());
  ok = out->close() && ok;
  if (!ok) return one_line(out->geterror());
  try {
    write_bytes_atomically(path, {reinterpret_cast<const char*>(encoded.data()), encoded.size()}, "the diff image");
  } catch (const RuntimeFailure& e) {
    return e.what();
  }
  return "";
}

// The R, G, B channels of a buffer read as float (by name, else the first three; grey: its one
// channel, `grey_to_rgb` repeats it three times), as the file stores them.
FloatImage colour_channels(const OIIO::ImageBuf& buf, bool grey_to_rgb) {
  const OIIO::ImageSpec& s = buf.spec();
  int rgb[3] = {s.channelindex("R"), s.channelindex("G"), s.channelindex("B")};
  if (rgb[0] < 0 || rgb[1] < 0 || rgb[2] < 0) {
    const bool grey = s.nchannels < 3;
    for (int i = 0; i < 3; ++i) rgb[i] = grey ? 0 : i;
    if (grey && !grey_to_rgb) rgb[1] = rgb[2] = -1;
  }
  const int n = rgb[1] < 0 ? 1 : 3;
  FloatImage out{s.width, s.height, n, std::vector<float>(size_t(s.width) * size_t(s.height) * size_t(n))};
  std::vector<float> pixels(size_t(s.width) * size_t(s.height) * size_t(s.nchannels));
  buf.get_pixels(buf.roi(), OIIO::TypeDesc::FLOAT, pixels.data());
  for (size_t p = 0; p < size_t(s.width) * size_t(s.height); ++p)
    for (int c = 0; c < n; ++c)
      out.values[p * size_t(n) + size_t(c)] = pixels[p * size_t(s.nchannels) + size_t(rgb[c])];
  return out;
}

// FLIP's input: sRGB-encoded RGB in [0, 1]. An 8/16-bit file holds that already; a float file
// (EXR) is linear and is clamped and encoded (LDR-FLIP; HDR-FLIP's exposures are not done).
FloatImage flip_input(const OIIO::ImageBuf& buf) {
  FloatImage rgb = colour_channels(buf, true);
  if (buf.nativespec().format.is_floating_point())  // spec() is FLOAT once read as float
    for (float& v : rgb.values) v = linear_to_srgb(std::clamp(v, 0.0f, 1.0f));
  return rgb;
}

bool wants_flip(const CompareThresholds& t, DiffMap map) {
  return t.flip || t.perceptual || t.flip_fail != kNoThreshold || t.flip_warn != kNoThreshold || map == DiffMap::Flip;
}

bool wants_ssim(const CompareThresholds& t) {
  return t.ssim || t.ssim_fail != -kNoThreshold || t.ssim_warn != -kNoThreshold;
}

// idiff's rule: fail when too many pixels fail or one exceeds hard_fail, else warn when too many
// pixels exceed the warn threshold. (Debian's idiff 2.4.7 skips the warn test when nothing fails.)
// The perceptual tests add their own: mean FLIP above, SSIM below the threshold.
CompareVerdict decide(const CompareResult& r, const CompareThresholds& t) {
  const double pixels = static_cast<double>(r.pixels);
  if (static_cast<double>(r.fail_pixels) > t.fail_percent / 100.0 * pixels || r.max_error > t.hard_fail ||
      (r.flip_mean && *r.flip_mean > flip_fail_threshold(t)) || (r.ssim && *r.ssim < t.ssim_fail))
    return CompareVerdict::Fail;
  if (static_cast<double>(r.warn_pixels) > t.warn_percent / 100.0 * pixels ||
      (r.flip_mean && *r.flip_mean > t.flip_warn) || (r.ssim && *r.ssim < t.ssim_warn))
    return CompareVerdict::Warn;
  return CompareVerdict::Pass;
}

// The FLIP map in magma colours, RGB; linear in a float format (EXR), so that it shows the same.
OIIO::ImageBuf flip_diff_image(const FloatImage& map, const std::string& path) {
  const std::string ext = lower_extension(path);
  const bool linear = ext == ".exr" || ext == ".hdr";
  OIIO::ImageBuf out(OIIO::ImageSpec(map.width, map.height, 3, OIIO::TypeDesc::FLOAT));
  std::vector<float> rgb(map.values.size() * 3);
  for (size_t i = 0; i < map.values.size(); ++i) {
    const std::array<float, 3> c = magma(map.values[i]);
    for (size_t k = 0; k < 3; ++k) rgb[i * 3 + k] = linear ? srgb_to_linear(c[k]) : c[k];
  }
  out.set_pixels(out.roi(), OIIO::TypeDesc::FLOAT, rgb.data());
  return out;
}

OIIO::ImageBuf absolute_diff_image(const OIIO::ImageBuf& A, const OIIO::ImageBuf& B, float scale) {
  const OIIO::ImageSpec& s = A.spec();
  OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(A, B);
  diff = OIIO::ImageBufAlgo::mul(diff, scale);
  if (s.alpha_channel >= 0)
    OIIO::ImageBufAlgo::fill(diff, {1.0f},
                             OIIO::ROI(0, s.width, 0, s.height, 0, 1, s.alpha_channel, s.alpha_channel + 1));
  return diff;
}

}  // namespace

CompareResult oiio_compare_images(const std::string& a, const std::string& b, const CompareThresholds& t,
                                  const std::string& diff_path, float diff_scale, DiffMap diff_map,
                                  long long max_pixels) {
  OIIO::ImageBuf A, B;
  LibraryStderr quiet;  // libpng's own "libpng error:" lines: the message has their reason
  if (std::optional<CompareResult> why = read_pair(A, B, a, b, max_pixels)) {
    quiet.read_failed();
    return *why;
  }
  const OIIO::ImageSpec& sa = A.spec();
  const auto cr = OIIO::ImageBufAlgo::compare(A, B, static_cast<float>(t.fail), static_cast<float>(t.warn));
  // cr.error is not an error report: OIIO 2.4 sets it whenever some pixel exceeds `fail`.
  CompareResult r;
  r.width = sa.width;
  r.height = sa.height;
  r.channels = sa.nchannels;
  r.max_error = cr.maxerror;
  r.mean_error = cr.meanerror;
  r.rms_error = cr.rms_error;
  r.psnr = cr.PSNR;
  r.max_x = cr.maxx;
  r.max_y = cr.maxy;
  r.max_channel = cr.maxc;
  r.warn_pixels = static_cast<long long>(cr.nwarn);
  r.fail_pixels = static_cast<long long>(cr.nfail);
  r.pixels = static_cast<long long>(sa.width) * sa.height;
  r.warn_percent = r.pixels ? 100.0 * static_cast<double>(r.warn_pixels) / static_cast<double>(r.pixels) : 0.0;
  r.fail_percent = r.pixels ? 100.0 * static_cast<double>(r.fail_pixels) / static_cast<double>(r.pixels) : 0.0;
  FloatImage flip_map;
  if (wants_flip(t, diff_map)) {
    // B is the reference; LDR-FLIP is symmetric, so the order does not change the value.
    flip_map = flip_error_map(flip_input(B), flip_input(A), FlipParams{.pixels_per_degree = t.flip_pixels_per_degree});
    r.flip_mean = mean_value(flip_map);
    r.flip_max = flip_map.values.empty() ? 0.0 : *std::max_element(flip_map.values.begin(), flip_map.values.end());
  }
  if (wants_ssim(t)) {
    const SsimParams ssim;
    const int window = 2 * ssim.radius + 1;
    if (sa.width >= window && sa.height >= window)
      r.ssim = mean_ssim(colour_channels(A, false), colour_channels(B, false), ssim);
    else
      r.message = a + ": is " + std::to_string(sa.width) + "x" + std::to_string(sa.height) +
                  " pixels; expected at least " + std::to_string(window) + "x" + std::to_string(window) +
                  " for SSIM's window";
  }
  r.verdict = r.message.empty() ? decide(r, t) : CompareVerdict::Fail;
  if (!diff_path.empty()) {
    OIIO::ImageBuf diff =
        diff_map == DiffMap::Flip ? flip_diff_image(flip_map, diff_path) : absolute_diff_image(A, B, diff_scale);
    if (const std::string why = write_diff(diff, diff_path); !why.empty())
      r.message = diff_path + ": cannot write the diff image: " + why;
  }
  return r;
}

}  // namespace pv::oiio_module
