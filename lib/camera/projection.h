// polyview camera: the CPU twin of the vertex program, compiled from the very same sources
// (shaders/projection.glsl, frame_interface.glsl, singh.glsl, widgets.glsl) with GLM standing in for GLSL's types
// and functions; frame_interface.glsl also gives the C++ side the GPU interface's constants.
#pragma once

#include <glm/glm.hpp>

#define PV_FN inline
namespace pv::glsl {
using namespace glm;
#include "projection.glsl"
#include "frame_interface.glsl"
#include "singh.glsl"
#include "widgets.glsl"
}  // namespace pv::glsl
#undef PV_FN

namespace pv {
using glsl::PvCamera;
using glsl::PvFrame;
static_assert(sizeof(PvCamera) == 8 * 16, "PvCamera must match the std140 layout of the GLSL struct");
static_assert(sizeof(PvFrame) == (8 + 2 * PV_MAX_LIGHTS + 2) * 16, "PvFrame must match the std140 block Frame");
}  // namespace pv
