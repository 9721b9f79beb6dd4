// polyview ibr: capturing an object movie with polyview's own renderer: a mesh (or a scene's
// meshes) seen from the acquisition sphere around the object's center, alpha = coverage.
#pragma once

#include <functional>

#include "gpu/context.h"
#include "ibr/capture_settings.h"
#include "ibr/object_movie.h"

namespace pv {

// Renders every view with one GL context and writes view_NNNN.png (atomically) and then
// manifest.json. The object frame: origin at the center of the meshes' world bounding box;
// ORF x = world +z, y = world +x, z = world +y (the scene's up). Lights: a scene's own (a
// headlight follows each camera); a mesh gets three directional lights fixed to the object, so
// its shading is the same in every view. `on_view(i, count)` reports progress.
ObjectMovie capture_object_movie(const CaptureSettings& settings, Backend backend,
                                 const std::function<void(int, int)>& on_view = {});

}  // namespace pv
