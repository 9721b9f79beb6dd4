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

namespace {

// pv_view_point as a matrix: view = V * (p, 1), rows r, u, f translated by -eye.
glm::mat4 view_matrix(const PvCamera& c) {
  glm::mat4 view(1.0f);  // column-major: view[col][row]
  for (int col = 0; col < 3; ++col) {
    view[col][0] = c.right[col];
    view[col][1] = c.up[col];
    view[col][2] = c.forward[col];
  }
  const glm::vec3 eye(c.eye);
  view[3] = glm::vec4(-glm::dot(glm::vec3(c.right), eye), -glm::dot(glm::vec3(c.up), eye),
                      -glm::dot(glm::vec3(c.forward), eye), 1.0f);
  return view;
}

}  // namespace

glm::mat4 world_to_camera_matrix(const LinearCamera& camera) {
  // OpenEXR's camera looks down -z: pv_view_point's rows r, u and -f.
  glm::mat4 m = view_matrix(make_gpu_camera(camera, 1.0f));
  for (int col = 0; col < 4; ++col) m[col][2] = -m[col][2];
  return m;
}

glm::mat4 world_to_ndc_matrix(const PvCamera& c) {
  // pv_clip_from_view, the one projection, is affine in the view point: its matrix has the image
  // of the view origin as last column and the images of the unit axes, less that, as the others.
  const glm::vec4 origin = glsl::pv_clip_from_view(c, glm::vec3(0.0f));
  glm::mat4 proj(0.0f);
  for (int col = 0; col < 3; ++col) {
    glm::vec3 axis(0.0f);
    axis[col] = 1.0f;
    proj[col] = glsl::pv_clip_from_view(c, axis) - origin;
  }
  proj[3] = origin;
  // Its clip z is (2 z_s - 1) w for GL; the metadata's divide gives z_s itself: z := (z + w) / 2.
  for (int col = 0; col < 4; ++col) proj[col][2] = 0.5f * (proj[col][2] + proj[col][3]);
  return proj * view_matrix(c);
}

}  // namespace pv
