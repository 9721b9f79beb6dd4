// polyview camera: the CPU twin of the vertex program, compiled from the very same sources
// (shaders/projection.glsl, shaders/singh.glsl, shaders/widgets.glsl) with GLM standing in for GLSL's types and
// functions.
#pragma once

#include <glm/glm.hpp>

#define PV_FN inline
namespace pv::glsl {
using namespace glm;
#include "projection.glsl"
#include "singh.glsl"
#include "widgets.glsl"
}  // namespace pv::glsl
#undef PV_FN

namespace pv {
using glsl::PvCamera;
static_assert(sizeof(PvCamera) == 8 * 16, "PvCamera must match the std140 layout of the GLSL struct");
}  // namespace pv
