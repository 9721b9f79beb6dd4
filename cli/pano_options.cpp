#include "cli/pano_options.h"

#include <cstdio>
#include <cstdlib>
#include <vector>

#include "cli/backend_option.h"
#include "core/error.h"
#include "core/resource_limits.h"

namespace pv::cli {
namespace {

std::string quoted(const std::string& text) {  // built by appending: GCC 12's -Wrestrict misfires on "\"" + s
  std::string q = "\"";
  q += text;
  q += "\"";
  return q;
}

// Comma-separated numbers; `unit` is an allowed suffix of the last one (e.g. "px"), reported in
// `had_unit`.
std::vector<double> parse_numbers(const std::string& text, const char* option, const char* expected,
                                  const std::string& unit = "", bool* had_unit = nullptr) {
  std::vector<double> out;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = text.find(',', start);
    std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const bool last = comma == std::string::npos;
    if (last && !unit.empty() && item.size() > unit.size() &&
        item.compare(item.size() - unit.size(), unit.size(), unit) == 0) {
      item.resize(item.size() - unit.size());
      if (had_unit) *had_unit = true;
    }
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size()) {
      throw InputError(option, "", quoted(text) + " is not " + expected);
    }
    out.push_back(v);
    if (last) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

void add_pano_view_options(CLI::App& cmd, PanoViewOptions& o) {
  cmd.add_option("--projection", o.projection, "Panorama projection: equirectangular (2:1) | cylindrical")
      ->check(CLI::IsMember(enum_name_list<PanoProjection>()))
      ->default_val("equirectangular");
  cmd.add_option("--vfov", o.vfov,
                 "Cylindrical: vertical field of view in degrees, top to bottom edge, symmetric about the horizon "
                 "(default: square pixels on the horizon, tan(vfov/2) = pi H / W)")
      ->check(CLI::Range(0.0, 179.9));
  cmd.add_option("--view", o.view,
                 "PAN,TILT,FOV in degrees (pan 0 = the panorama's center column, increasing to the right; tilt up "
                 "positive; FOV vertical), or PAN,TILT,Fpx with the focal length in pixels")
      ->required();
  cmd.add_option("--size", o.size, "View size WxH in pixels")->required();
  cmd.add_option("--exposure", o.exposure,
                 "Exposure in EV for 8-bit (PNG) output: sRGB(clamp(2^EV x radiance)); EXR stays linear")
      ->default_val(0.0);
  add_backend_option(cmd, o.backend);
}

DewarpedView parse_view(const std::string& view, const std::string& size) {
  DewarpedView v;
  bool focal = false;
  const std::vector<double> n =
      parse_numbers(view, "--view", "PAN,TILT,FOV; expected e.g. 30,-10,60 (degrees) or 30,-10,800px", "px", &focal);
  if (n.size() != 3)
    throw InputError(
        "--view", "",
        quoted(view) + " has " + std::to_string(n.size()) + " numbers; expected PAN,TILT,FOV, e.g. 30,-10,60");
  v.pan = n[0];
  v.tilt = n[1];
  if (focal)
    v.focal_px = n[2] > 0.0 ? n[2] : -1.0;
  else
    v.fov_y = n[2];
  if (focal && !(n[2] > 0.0))
    throw InputError("--view", "focal", "is not positive; expected a focal length > 0 pixels");
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(size.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X'))
    throw InputError("--size", "", quoted(size) + " is not WxH; expected e.g. 640x480");
  if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide)
    throw InputError("--size", "",
                     quoted(size) + ": expected 1.." + std::to_string(kMaxImageSide) + " pixels each way");
  v.width = w;
  v.height = h;
  validate_view(v, "--view");
  return v;
}

SrfClicks parse_points(const std::string& text) {
  const std::vector<double> n =
      parse_numbers(text, "--points", "OX,OY,XX,XY,YX,YY,ZX,ZY; expected eight pixel coordinates");
  if (n.size() != 8)
    throw InputError("--points", "",
                     quoted(text) + " has " + std::to_string(n.size()) +
                         " numbers; expected eight: OX,OY,XX,XY,YX,YY,ZX,ZY (view pixels)");
  return SrfClicks{{n[0], n[1]}, {n[2], n[3]}, {n[4], n[5]}, {n[6], n[7]}};
}

Panorama load_options_panorama(const PanoViewOptions& o) {
  return load_panorama(o.pano, enum_from_name<PanoProjection>(o.projection).value(), o.vfov);  // IsMember-checked
}

}  // namespace pv::cli
