// polyview ibr: capturing an object movie with polyview's own renderer: a mesh (or a scene's
// meshes) seen from the acquisition sphere around the object's center, alpha = coverage.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "gpu/context.h"
#include "ibr/capture_plan.h"
#include "ibr/object_movie.h"

namespace pv {

struct CaptureSettings {
  std::string source;            // a scene (.json), a mesh file, or a built-in mesh's name
  AngleSteps pan, tilt;          // degrees
  int width = 0, height = 0;     // pixels
  double radius = 0.0;           // rho, world units; 0 = the object's bounding sphere fills ~87% of the frame
  double fov_y = 30.0;           // degrees, vertical
  double jitter = 0.0;           // degrees (capture_plan.h)
  uint32_t seed = 0;
  int samples = 4;               // MSAA
  std::filesystem::path output;  // the OM's folder
};

// Renders every view with one GL context and writes view_NNNN.png (atomically) and then
// manifest.json. The object frame: origin at the center of the meshes' world bounding box;
// ORF x = world +z, y = world +x, z = world +y (the scene's up). Lights: a scene's own (a
// headlight follows each camera); a mesh gets three directional lights fixed to the object, so
// its shading is the same in every view. `on_view(i, count)` reports progress.
ObjectMovie capture_object_movie(const CaptureSettings& settings, Backend backend,
                                 const std::function<void(int, int)>& on_view = {});

}  // namespace pv
