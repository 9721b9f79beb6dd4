// polyview pano: a panorama image (equirectangular or cylindrical) as loaded from any file
// OpenImageIO reads, with the projection that maps its pixels to directions (docs/PANORAMAS.md).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "image/image.h"

namespace pv {

enum class PanoProjection { Equirectangular, Cylindrical };
// The one name table for projections, shared by the CLI and messages (core/enum_names.h).
inline constexpr const char* kPanoProjectionNames[] = {"equirectangular", "cylindrical"};
constexpr const auto& enum_names(PanoProjection) { return kPanoProjectionNames; }


struct Panorama {
  PanoProjection projection = PanoProjection::Equirectangular;
  // Cylindrical only: the vertical field of view, degrees, from the image's top edge to its bottom
  // edge, symmetric about the horizon (rows are linear in tan(tilt)). Filled by load_panorama:
  // given, or from the aspect with square pixels on the horizon, tan(vfov/2) = pi H / W.
  double vfov = 0.0;
  Image image;       // linear RGB premultiplied by alpha, top row first (pv::read_image)
  std::string file;  // as given, for messages
};

// Checks the header of `path` (equirectangular is 2:1: width = 2 height, one pixel either way
// allowed; a cylinder's vfov in (0, 180), 0 = from the aspect), then reads it with
// pv::read_image_fitted to at most kMaxImageSide (core/resource_limits.h) a side: a larger file
// is resampled to fit as it is decoded. Throws InputError naming the file and
// what was found, before any pixel is decoded.
Panorama load_panorama(const std::filesystem::path& path, PanoProjection projection, double vfov = 0.0);

// tan(vfov / 2) of a cylindrical panorama (the value pv_pano_uv reads).
double cylinder_tan_half(const Panorama& panorama);

}  // namespace pv
