// polyview pano: the panorama's mapping from world directions to texture coordinates, compiled
// from the same source as the dewarp fragment program (shaders/pano_mapping.glsl). Directions
// from C_P by pan and tilt: core/pan_tilt.h (PRF: z up, x = pan 0 tilt 0, pan to the right).
#pragma once

#include <glm/glm.hpp>

#define PV_FN inline
namespace pv::glsl {
using namespace glm;
#include "pano_mapping.glsl"
}  // namespace pv::glsl
#undef PV_FN

#include "core/pan_tilt.h"  // the directions of pan and tilt from C_P
#include "pano/panorama.h"

namespace pv {

// pv_pano_uv's `map` argument for a panorama: (projection, tan(vfov/2), 0, 0).
glm::vec4 pano_map_of(const Panorama& panorama);

}  // namespace pv
