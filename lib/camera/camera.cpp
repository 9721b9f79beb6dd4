#include "camera/camera.h"

#include <cmath>

#include "camera/lens.h"

namespace pv {

ViewBasis look_at_basis(const LinearCamera& camera) {
  ViewBasis basis;
  basis.forward = glm::normalize(camera.center - camera.eye);
  basis.right = glm::normalize(glm::cross(basis.forward, camera.up));
  basis.up = glm::cross(basis.right, basis.forward);
  return basis;
}

PvCamera make_gpu_camera(const LinearCamera& camera, float aspect, const Viewport& viewport) {
  const ViewBasis basis = look_at_basis(camera);
  PvCamera gpu{};
  gpu.eye = glm::vec4(camera.eye, 1.0f);
  gpu.right = glm::vec4(basis.right, 0.0f);
  gpu.up = glm::vec4(basis.up, 0.0f);
  gpu.forward = glm::vec4(basis.forward, 0.0f);
  const float zoom = focal_from_fov(camera.fov_y);  // canonical units: 1 / tan(fov_y / 2)
  gpu.lens = glm::vec4(zoom, aspect, camera.near, camera.far);
  gpu.cop = glm::vec4(camera.cop, 0.0f, 0.0f);
  gpu.viewport = glm::vec4(viewport.sx, viewport.sy, viewport.tx, viewport.ty);
  gpu.depth_range = glm::vec4(viewport.z0, viewport.z1, 0.0f, 0.0f);
  return gpu;
}

glm::vec3 project_point(const PvCamera& camera, glm::vec3 world) {
  return glsl::pv_screen_from_clip(glsl::pv_clip_from_world(camera, world));
}

glm::mat4 world_to_camera_matrix(const LinearCamera& camera) {
  const ViewBasis b = look_at_basis(camera);
  // Rows r, u, -f (camera looks down -z), translated by -eye.
  glm::mat4 m(1.0f);
  for (int col = 0; col < 3; ++col) {
    m[col][0] = b.right[col];
    m[col][1] = b.up[col];
    m[col][2] = -b.forward[col];
  }
  m[3] = glm::vec4(-glm::dot(b.right, camera.eye), -glm::dot(b.up, camera.eye), glm::dot(b.forward, camera.eye), 1.0f);
  return m;
}

glm::mat4 world_to_ndc_matrix(const PvCamera& c) {
  // The same affine-then-divide steps as pv_clip_from_view, written as a matrix: clip = M * (p, 1).
  glm::mat4 view(1.0f);
  for (int col = 0; col < 3; ++col) {
    view[col][0] = c.right[col];
    view[col][1] = c.up[col];
    view[col][2] = c.forward[col];
  }
  const glm::vec3 eye(c.eye);
  view[3] = glm::vec4(-glm::dot(glm::vec3(c.right), eye), -glm::dot(glm::vec3(c.up), eye),
                      -glm::dot(glm::vec3(c.forward), eye), 1.0f);
  glm::mat4 proj(0.0f);  // column-major: proj[col][row]
  const float n = c.lens.z, f = c.lens.w;
  const float z0 = c.depth_range.x, dz = c.depth_range.y - c.depth_range.x;
  proj[0][0] = c.viewport.x * c.lens.x / c.lens.y;
  proj[1][1] = c.viewport.y * c.lens.x;
  proj[2][0] = c.viewport.x * c.cop.x + c.viewport.z;
  proj[2][1] = c.viewport.y * c.cop.y + c.viewport.w;
  // z_s * w = z0 * w + dz * f/(f-n) * (w - n), as in the shader (there mapped to 2 z_s - 1).
  proj[2][2] = z0 + dz * f / (f - n);
  proj[3][2] = -dz * f * n / (f - n);
  proj[2][3] = 1.0f;
  return proj * view;
}

}  // namespace pv
