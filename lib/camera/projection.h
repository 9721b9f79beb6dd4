// polyview camera: the CPU twin of the vertex program's projection, compiled from the very same
// source (shaders/projection.glsl) with GLM standing in for GLSL's types and functions.
#pragma once

#include <glm/glm.hpp>

#define PV_FN inline
namespace pv::glsl {
using namespace glm;
#include "projection.glsl"
}  // namespace pv::glsl
#undef PV_FN

namespace pv {
using glsl::PvCamera;
static_assert(sizeof(PvCamera) == 8 * 16, "PvCamera must match the std140 layout of the GLSL struct");
}  // namespace pv
