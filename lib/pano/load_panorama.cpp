#include <cmath>
#include <cstdio>
#include <string>

#include "camera/field_of_view.h"
#include "core/enum_names.h"
#include "core/error.h"
#include "core/resource_limits.h"
#include "image/image_io.h"
#include "image/image_read.h"
#include "pano/panorama.h"

namespace pv {

double cylinder_tan_half(const Panorama& panorama) { return std::tan(panorama.vfov * M_PI / 360.0); }

// Every check is on the header's size, before a pixel is decoded: a 261 KB PNG of 16384x16384
// decoded to 5.5 GB before its 1:1 aspect was refused.
Panorama load_panorama(const std::filesystem::path& path, PanoProjection projection, double vfov) {
  Panorama p;
  p.file = path.string();
  p.projection = projection;
  const ImageHeader header = read_image_header(path);  // InputError naming the file when missing or unreadable
  const int w = header.width, h = header.height;
  const std::string size = std::to_string(w) + "x" + std::to_string(h);
  if (projection == PanoProjection::Equirectangular) {
    if (std::abs(w - 2 * h) > 1) {
      char found[64];
      std::snprintf(found, sizeof(found), "%.4g:1", static_cast<double>(w) / h);
      throw InputError(p.file, "",
                       "an equirectangular panorama is 2:1 (360 x 180 degrees), found " + size + " (" + found +
                           "); expected width = 2 x height, or --projection cylindrical");
    }
  } else {
    if (!(vfov == 0.0 || is_field_of_view(vfov)))
      throw InputError(
          p.file, "vfov",
          "is " + std::to_string(vfov) + "; expected a cylinder's vertical field of view in (0, 180) degrees");
    p.vfov = vfov > 0.0 ? vfov : 360.0 / M_PI * std::atan(M_PI * h / w);  // the file's aspect, not a resampled one
  }
  // Larger than every GL 4.5 texture may be: resampled on load, never decoded at full size.
  p.image = read_image_fitted(path, kMaxImageSide, kMaxImageSide);
  if (p.image.width <= 0 || p.image.height <= 0 ||
      p.image.rgba.size() != static_cast<size_t>(p.image.width) * p.image.height * 4)
    throw InputError(p.file, "", "the image is empty (" + size + "); expected a panorama");
  return p;
}

}  // namespace pv
