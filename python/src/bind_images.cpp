// read_image, write_image and compare through the project's image layer (lib/image, its
// OpenImageIO module), with the GIL released while files are read and written.
#include <pybind11/stl/filesystem.h>

#include "arrays.h"
#include "bindings.h"
#include "core/error.h"
#include "core/file_name.h"
#include "image/compare.h"
#include "image/image_io.h"
#include "text.h"

namespace py = pybind11;

namespace pv::python {
namespace {

py::object read(const std::filesystem::path& path, bool aovs) {
  Image image;
  {
    py::gil_scoped_release unlocked;
    image = read_image(path);
  }
  if (!aovs) return rgba_array(image);
  return image_arrays(image);
}

void write(const std::filesystem::path& path, const py::handle& array, const py::handle& metadata, int bit_depth) {
  const std::string ext = lower_extension(path);
  if (ext != ".png" && ext != ".exr")
    throw InputError(path.string(), "", "has no .png or .exr extension; expected one");
  const ImageFormat format = ext == ".exr" ? ImageFormat::Exr : ImageFormat::Png;
  if (bit_depth == 0) bit_depth = format == ImageFormat::Exr ? 32 : 8;
  const bool ok =
      format == ImageFormat::Png ? (bit_depth == 8 || bit_depth == 16) : (bit_depth == 16 || bit_depth == 32);
  if (!ok)
    throw InputError(
        path.string(), "bit_depth",
        "is " + std::to_string(bit_depth) + "; expected " + (format == ImageFormat::Png ? "8 or 16" : "16 or 32"));
  const Image image = image_from_array(array);
  ImageMetadata meta;
  if (!metadata.is_none())
    for (const auto& [key, value] : metadata.cast<py::dict>())
      meta.extra.emplace_back(py::str(key).cast<std::string>(), py::str(value).cast<std::string>());
  py::gil_scoped_release unlocked;
  write_image(image, path, format, bit_depth, meta);
}

double or_none(const py::handle& value, double fallback) { return value.is_none() ? fallback : value.cast<double>(); }

py::dict result_dict(const CompareResult& r) {
  py::dict d;
  d["verdict"] = std::string(verdict_name(r.verdict));
  d["width"] = r.width;
  d["height"] = r.height;
  d["max_error"] = r.max_error;
  d["max_pixel"] = py::make_tuple(r.max_x, r.max_y);
  d["max_channel"] = r.max_channel;
  d["mean_error"] = r.mean_error;
  d["rms_error"] = r.rms_error;
  d["psnr"] = r.psnr;
  d["warn_pixels"] = r.warn_pixels;
  d["fail_pixels"] = r.fail_pixels;
  d["pixels"] = r.pixels;
  d["warn_percent"] = r.warn_percent;
  d["fail_percent"] = r.fail_percent;
  if (r.flip_mean) d["flip"] = py::dict(py::arg("mean") = *r.flip_mean, py::arg("max") = r.flip_max);
  if (r.ssim) d["ssim"] = *r.ssim;
  if (!r.message.empty()) d["message"] = text(r.message);
  return d;
}

py::dict compare(const std::filesystem::path& a, const std::filesystem::path& b, const py::kwargs& options) {
  CompareThresholds t;
  std::string diff, diff_map = "absolute";
  double scale = 1.0;
  for (const auto& [key, value] : options) {
    const std::string k = py::str(key).cast<std::string>();
    if (k == "fail")
      t.fail = value.cast<double>();
    else if (k == "failpercent")
      t.fail_percent = value.cast<double>();
    else if (k == "hardfail")
      t.hard_fail = or_none(value, kNoThreshold);
    else if (k == "warn")
      t.warn = value.cast<double>();
    else if (k == "warnpercent")
      t.warn_percent = value.cast<double>();
    else if (k == "perceptual")
      t.perceptual = value.cast<bool>();
    else if (k == "flip")
      t.flip = value.cast<bool>();
    else if (k == "flip_fail")
      t.flip_fail = or_none(value, kNoThreshold);
    else if (k == "flip_warn")
      t.flip_warn = or_none(value, kNoThreshold);
    else if (k == "flip_ppd")
      t.flip_pixels_per_degree = value.cast<double>();
    else if (k == "ssim")
      t.ssim = value.cast<bool>();
    else if (k == "ssim_fail")
      t.ssim_fail = or_none(value, -kNoThreshold);
    else if (k == "ssim_warn")
      t.ssim_warn = or_none(value, -kNoThreshold);
    else if (k == "diff")
      diff = value.is_none() ? "" : value.cast<std::filesystem::path>().string();
    else if (k == "scale")
      scale = value.cast<double>();
    else if (k == "diff_map")
      diff_map = py::str(value).cast<std::string>();
    else
      throw py::type_error("compare() got an unexpected keyword argument '" + k + "'");
  }
  if (diff_map != "absolute" && diff_map != "flip")
    throw InputError("", "diff_map", "\"" + diff_map + "\" is not a diff map; expected \"absolute\" or \"flip\"");
  const DiffMap map = diff_map == "flip" ? DiffMap::Flip : DiffMap::Absolute;
  CompareResult r;
  {
    py::gil_scoped_release unlocked;
    r = compare_images(a.string(), b.string(), t, diff, static_cast<float>(scale), map);
  }
  return result_dict(r);
}

}  // namespace

void bind_images(py::module_& m) {
  m.def("read_image", &read, R"(read_image(path, aovs=False)

An image file as polyview reads it: a float32 (height, width, 4) array of linear premultiplied
RGBA (8/16-bit files are taken as sRGB with straight alpha, EXR as linear premultiplied). With
aovs=True a dict: "rgba", "Z" when the file has depth, and its other channels by name.
Raises InputError when the file is missing or not a readable image.)",
        py::arg("path"), py::arg("aovs") = false);
  m.def("write_image", &write, R"(write_image(path, array, metadata=None, bit_depth=None)

Writes a (height, width, 4) linear premultiplied RGBA array (or (h, w, 3), opaque) as polyview
writes frames, atomically: .png un-premultiplied and sRGB-encoded (8 or 16 bits, default 8),
.exr linear (16 = half, 32 = float, default 32). metadata: {key: text}, stored as "polyview:key".)",
        py::arg("path"), py::arg("array"), py::arg("metadata") = py::none(), py::arg("bit_depth") = 0);
  m.def("compare", &compare, R"(compare(a, b, *, fail=1e-6, failpercent=0, hardfail=None, warn=1e-6,
        warnpercent=0, perceptual=False, flip=False, flip_fail=None, flip_warn=None, flip_ppd=None,
        ssim=False, ssim_fail=None, ssim_warn=None, diff=None, scale=1.0, diff_map="absolute")

Compares image files a and b (the reference) as `polyview compare` does, with idiff's thresholds
and verdicts. Returns the metrics as `compare --json` prints them: "verdict" ("pass", "warn",
"fail", "different-size", "file-error"), max_error, mean_error, rms_error, psnr, warn_pixels,
fail_pixels, ... and "message" when the files could not be compared. diff: write the difference
image there (|a - b| * scale, or the FLIP map with diff_map="flip").)",
        py::arg("a"), py::arg("b"));
}

}  // namespace pv::python
