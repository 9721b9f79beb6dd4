// polyview scene: the section readers shared between the loader's files (not a public API).
#pragma once

#include "scene/json_fields.h"
#include "scene/scene.h"

namespace pv {

// The fields of a linear camera in `f` (the caller calls f.finish()), validated.
LinearCamera read_camera(JsonFields& f);

// Singh's "cameras", "master" and "blend" of the root object, validated (load_singh.cpp).
void read_singh_cameras(JsonFields& root, Scene& scene);

}  // namespace pv
