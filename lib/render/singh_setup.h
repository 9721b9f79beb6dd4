// polyview render: a scene's exploratory cameras in the form Singh's vertex program and its CPU
// twin read (PvSingh); setup.x = 0 when the scene has a single linear camera.
#pragma once

#include "camera/singh.h"
#include "scene/scene.h"

namespace pv {

PvSingh singh_uniforms(const Scene& scene);

}  // namespace pv
