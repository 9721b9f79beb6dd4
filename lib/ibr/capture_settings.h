// polyview ibr: how an object movie is captured with polyview's renderer: the source, the
// directions, the image size and the acquisition sphere (capture_object_movie.h, view_renderer.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "ibr/capture_plan.h"

namespace pv {

struct CaptureSettings {
  std::string source;         // a scene (.json), a mesh file, or a built-in mesh's name
  AngleSteps pan, tilt;       // degrees
  int width = 0, height = 0;  // pixels
  double radius = 0.0;        // rho, world units; 0 = the object's bounding sphere fills ~87% of the frame
  double fov_y = 30.0;        // degrees, vertical
  double jitter = 0.0;        // degrees (capture_plan.h)
  uint32_t seed = 0;
  int samples = 4;               // MSAA
  std::filesystem::path output;  // the OM's folder
  CaptureNames names;            // how errors name the settings above (om capture: its flags)
};

}  // namespace pv
