#include "image/compare.h"
#include "image/oiio_module.h"
#include "image/oiio_module_stderr.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <utility>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/input_file.h"

namespace pv::oiio_module {
namespace {

constexpr const char* kExpectedImage = "; expected a whole PNG, EXR or other image file";

CompareResult failure(LibraryStderr& quiet, std::string message) {
  quiet.read_failed();
  CompareResult r;
  r.verdict = CompareVerdict::Fail;
  r.message = std::move(message);
  return r;
}

// idiff's rule: fail when too many pixels fail or one exceeds hard_fail, else warn when too many
// pixels exceed the warn threshold. (Debian's idiff 2.4.7 skips the warn test when nothing fails.)
CompareVerdict decide(const CompareResult& r, const CompareThresholds& t) {
  if (static_cast<double>(r.fail_pixels) > t.fail_percent / 100.0 * static_cast<double>(r.pixels) ||
      r.max_error > t.hard_fail)
    return CompareVerdict::Fail;
  if (static_cast<double>(r.warn_pixels) > t.warn_percent / 100.0 * static_cast<double>(r.pixels))
    return CompareVerdict::Warn;
  return CompareVerdict::Pass;
}

// The diff image encoded in memory, then written atomically like every output
// (core/atomic_file.h); "" or why it could not be.
std::string write_diff(const OIIO::ImageBuf& diff, const std::string& path) {
  std::vector<unsigned char> encoded;
  OIIO::Filesystem::IOVecOutput memory(encoded);
  auto out = OIIO::ImageOutput::create(path);
  if (!out) return "no OpenImageIO writer for it: " + one_line(OIIO::geterror());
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

}  // namespace

CompareResult oiio_compare_images(const std::string& a, const std::string& b, const CompareThresholds& t,
                                  const std::string& diff_path, float diff_scale, long long max_pixels) {
  LibraryStderr quiet;  // libpng's own "libpng error:" lines: the message has their reason
  OIIO::ImageBuf A(a), B(b);
  // Headers first: a claimed size is checked before the pixels are allocated.
  for (auto [buf, name] : {std::pair{&A, &a}, std::pair{&B, &b}}) {
    if (const std::string why = not_a_regular_file(*name); !why.empty())
      return failure(quiet, *name + ": " + why + "; expected a regular file (an image)");
    if (!buf->init_spec(*name, 0, 0))
      return failure(quiet, *name + ": header: cannot read image: " + one_line(buf->geterror()) + kExpectedImage);
    const std::string why = image_size_problem(buf->spec().width, buf->spec().height, max_pixels);
    if (!why.empty()) return failure(quiet, *name + ": header: " + why);
  }
  if (!A.read(0, 0, true, OIIO::TypeDesc::FLOAT))
    return failure(quiet, a + ": pixel data: cannot read image: " + one_line(A.geterror()) + kExpectedImage);
  if (!B.read(0, 0, true, OIIO::TypeDesc::FLOAT))
    return failure(quiet, b + ": pixel data: cannot read image: " + one_line(B.geterror()) + kExpectedImage);
  const OIIO::ImageSpec &sa = A.spec(), &sb = B.spec();
  if (sa.width != sb.width || sa.height != sb.height)
    return failure(quiet, "images differ in size: " + a + " is " + std::to_string(sa.width) + "x" +
                              std::to_string(sa.height) + ", " + b + " is " + std::to_string(sb.width) + "x" +
                              std::to_string(sb.height) + "; expected the same size");
  if (sa.nchannels != sb.nchannels)
    return failure(quiet, "images differ in channel count: " + std::to_string(sa.nchannels) + " vs " +
                              std::to_string(sb.nchannels) + "; expected the same channels");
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
  r.verdict = decide(r, t);
  if (!diff_path.empty()) {
    OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(A, B);
    diff = OIIO::ImageBufAlgo::mul(diff, diff_scale);
    if (sa.alpha_channel >= 0)
      OIIO::ImageBufAlgo::fill(diff, {1.0f},
                               OIIO::ROI(0, sa.width, 0, sa.height, 0, 1, sa.alpha_channel, sa.alpha_channel + 1));
    if (const std::string why = write_diff(diff, diff_path); !why.empty())
      r.message = diff_path + ": cannot write the diff image: " + why;
  }
  return r;
}

}  // namespace pv::oiio_module
