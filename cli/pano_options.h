// polyview CLI: the options `dewarp` and `srf` share: the panorama, its projection, the view
// (--view PAN,TILT,FOV --size WxH), the exposure of 8-bit output and the GL backend.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "pano/dewarped_view.h"
#include "pano/panorama.h"
#include "pano/srf.h"

namespace pv::cli {

struct PanoViewOptions {
  std::string pano;  // panorama file
  std::string projection = "equirectangular";
  double vfov = 0.0;      // cylindrical: vertical field of view, degrees (0 = from the aspect)
  std::string view;       // PAN,TILT,FOV (degrees) or PAN,TILT,Fpx (focal length in pixels)
  std::string size;       // WxH
  double exposure = 0.0;  // EV: 8-bit output is sRGB(clamp(2^EV x radiance))
  std::string backend = "auto";
};

// Adds --projection, --vfov, --view, --size, --exposure and --backend (the panorama itself is
// added by each command: positional for dewarp, --pano for srf).
void add_pano_view_options(CLI::App& cmd, PanoViewOptions& options);

// "30,-10,60" or "30,-10,800px"; "640x480". Throw InputError naming the option.
DewarpedView parse_view(const std::string& view, const std::string& size);
// "OX,OY,XX,XY,YX,YY,ZX,ZY" in view pixels.
SrfClicks parse_points(const std::string& text);

// The panorama of the options (load_panorama with their projection and vfov).
Panorama load_options_panorama(const PanoViewOptions& options);

}  // namespace pv::cli
