// polyview camera: the linear (pinhole) camera of DESIGN.md, its look-at basis, and the conversion
// to the GPU form (PvCamera) that both the vertex program and the CPU twin project with.
#pragma once

#include <glm/glm.hpp>

#include "camera/projection.h"

namespace pv {

// A linear camera (world units; angles in degrees).
struct LinearCamera {
  glm::vec3 eye{0.0f, 0.0f, 5.0f};
  glm::vec3 center{0.0f, 0.0f, 0.0f};  // center of interest
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fov_y = 45.0f;  // degrees, vertical, in (0, 180)
  float near = 0.1f;    // > 0
  float far = 100.0f;   // > near
  glm::vec2 cop{0.0f};  // center-of-projection shift, canonical units, added after the divide
};

// Singh's viewport V_i: x_s = sx*x + tx, y_s = sy*y + ty, z_s = z0 + (z1 - z0)*z.
struct Viewport {
  float sx = 1.0f, sy = 1.0f, tx = 0.0f, ty = 0.0f;
  float z0 = 0.0f, z1 = 1.0f;
};

// Look-at basis: f = normalize(center - eye), r = normalize(f x up), u = r x f.
struct ViewBasis {
  glm::vec3 right{1.0f, 0.0f, 0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  glm::vec3 forward{0.0f, 0.0f, -1.0f};
};
ViewBasis look_at_basis(const LinearCamera& camera);

// The camera as the vertex program reads it, for an image of the given aspect (width/height).
PvCamera make_gpu_camera(const LinearCamera& camera, float aspect, const Viewport& viewport = {});

// Canonical screen position (x_s, y_s in [-1, 1], z_s in [0, 1]) of a world point.
glm::vec3 project_point(const PvCamera& camera, glm::vec3 world);

// Matrices for image metadata, from the projection of projection.glsl (pv_view_point, then
// pv_clip_from_view). world_to_camera: OpenEXR's convention (camera looks down -z);
// world_to_ndc: world -> canonical screen x_s, y_s and z_s (after the divide by w).
glm::mat4 world_to_camera_matrix(const LinearCamera& camera);
glm::mat4 world_to_ndc_matrix(const PvCamera& camera);

}  // namespace pv
