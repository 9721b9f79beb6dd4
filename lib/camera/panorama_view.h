// polyview camera: a pinhole view from a panorama's center (pan, tilt, fov or focal length, size),
// one type for the scene's augmented views and the pano module's dewarped views
// (lib/pano/dewarped_view.h has its camera and checks).
#pragma once

namespace pv {

struct DewarpedView {
  double pan = 0.0;       // degrees, right positive; 0 = the panorama's center column
  double tilt = 0.0;      // degrees, up positive, in [-90, 90]
  double fov_y = 60.0;    // vertical field of view, degrees, top edge to bottom edge of the image, in (0, 180)
  double focal_px = 0.0;  // focal length in pixels; > 0 replaces fov_y
  int width = 640;        // pixels; a scene's browsing view takes the output's size
  int height = 480;
};

}  // namespace pv
