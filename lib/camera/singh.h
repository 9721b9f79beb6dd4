// polyview camera: Singh's blend on the CPU (shaders/singh.glsl, compiled into pv::glsl by
// camera/projection.h), and the helpers that prepare its inputs from linear cameras.
#pragma once

#include <array>

#include <glm/glm.hpp>

#include "camera/camera.h"

namespace pv {

using glsl::PvInfluence;
using glsl::PvSingh;
using glsl::PvVolume;
using glsl::PvWeights;
using glsl::PvWidgetBlock;
inline constexpr int kMaxCameras = PV_MAX_CAMERAS;
static_assert(sizeof(PvInfluence) == 4 * 16 && sizeof(PvWeights) == 4 * 16, "std140 layout");
static_assert(sizeof(PvVolume) == 6 * 16 && sizeof(PvWidgetBlock) == kMaxCameras * 6 * 16,
              "std140 layout of the Widgets block");
static_assert(sizeof(PvSingh) == kMaxCameras * (8 + 4 + 1) * 16 + 2 * 16, "std140 layout of the Singh block");

// The unit quaternion (x, y, z, w) that turns camera space (x right, y up, -z forward) into
// world space, from the camera's look-at basis.
glm::vec4 camera_rotation(const PvCamera& camera);

// Weights of every camera at a world point (raw, then normalised), as the vertex program does.
PvWeights camera_weights(const std::array<PvCamera, kMaxCameras>& cameras,
                         const std::array<PvInfluence, kMaxCameras>& influences, int n, int master, glm::vec3 p,
                         const std::array<float, kMaxCameras>& painted = {});

}  // namespace pv
