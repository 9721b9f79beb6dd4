// polyview render: a scene's linear camera in the form the GPU and the CPU twin take (PvCamera),
// at its output's aspect; the Singh, widget and panorama set-ups start from it.
#pragma once

#include "camera/camera.h"
#include "scene/scene.h"

namespace pv {

// The output's width / height.
float scene_aspect(const Scene& scene);

// The GPU camera of the scene (for its output's aspect).
PvCamera scene_gpu_camera(const Scene& scene);

}  // namespace pv
