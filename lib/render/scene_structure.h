// polyview render: what a SceneRenderer is built for (meshes and how they are loaded, output
// size and format, camera and widget counts, painted sources). Two scenes with the same structure
// can share a renderer: set_scene moves from one to the other without reloading.
#pragma once

#include <string>

#include "scene/scene.h"

namespace pv {

// A text that two scenes share exactly when one renderer and its meshes serve both.
std::string scene_structure(const Scene& scene);

}  // namespace pv
