// Camera math: look-at basis, known projections, cop, viewport and depth mapping, and the
// metadata matrix against the shared projection code.
#include <gtest/gtest.h>

#include <cmath>

#include "camera/camera.h"
#include "camera/lens.h"

namespace pv {
namespace {

constexpr float kEps = 1e-5f;

void expect_near(glm::vec3 a, glm::vec3 b, float eps = kEps) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

LinearCamera front_camera() {
  LinearCamera c;
  c.eye = {0, 0, 5};
  c.center = {0, 0, 0};
  c.up = {0, 1, 0};
  c.fov_y = 90.0f;  // tan(45) = 1: easy numbers
  c.near = 1.0f;
  c.far = 11.0f;
  return c;
}

TEST(LookAt, BasisIsRightHandedOrthonormal) {
  LinearCamera c;
  c.eye = {3, 2, 1};
  c.center = {-1, 0.5f, 2};
  c.up = {0.2f, 1, 0};
  const ViewBasis b = look_at_basis(c);
  expect_near(b.forward, glm::normalize(c.center - c.eye));
  EXPECT_NEAR(glm::dot(b.right, b.up), 0.0f, kEps);
  EXPECT_NEAR(glm::dot(b.right, b.forward), 0.0f, kEps);
  EXPECT_NEAR(glm::length(b.right), 1.0f, kEps);
  expect_near(glm::cross(b.right, b.up), -b.forward);  // x right, y up, looking down -z
  EXPECT_GT(glm::dot(b.up, c.up), 0.0f);
}

TEST(LookAt, DefaultFrontCamera) {
  const ViewBasis b = look_at_basis(front_camera());
  expect_near(b.forward, {0, 0, -1});
  expect_near(b.right, {1, 0, 0});
  expect_near(b.up, {0, 1, 0});
}

TEST(Projection, KnownPoints) {
  const PvCamera c = make_gpu_camera(front_camera(), 1.0f);
  expect_near(project_point(c, {0, 0, 0}), {0, 0, project_point(c, {0, 0, 0}).z});
  // Depth 5 with fov 90: the frustum half-width is 5, so x = 5 maps to the right edge.
  expect_near(project_point(c, {5, 0, 0}), {1, 0, project_point(c, {0, 0, 0}).z});
  expect_near(project_point(c, {0, -2.5f, 0}), {0, -0.5f, project_point(c, {0, 0, 0}).z});
  // z: 0 at near, 1 at far, f (w - n) / ((f - n) w) between.
  EXPECT_NEAR(project_point(c, {0, 0, 4}).z, 0.0f, kEps);
  EXPECT_NEAR(project_point(c, {0, 0, -6}).z, 1.0f, kEps);
  EXPECT_NEAR(project_point(c, {0, 0, 0}).z, 11.0f * 4.0f / (10.0f * 5.0f), kEps);
}

TEST(Projection, AspectScalesX) {
  const PvCamera c = make_gpu_camera(front_camera(), 2.0f);
  EXPECT_NEAR(project_point(c, {5, 0, 0}).x, 0.5f, kEps);
  EXPECT_NEAR(project_point(c, {0, 5, 0}).y, 1.0f, kEps);
}

TEST(Projection, CopShiftsAfterDivide) {
  LinearCamera cam = front_camera();
  cam.cop = {0.25f, -0.5f};
  const PvCamera c = make_gpu_camera(cam, 1.0f);
  // The same shift at every depth: an off-axis camera, not a moved one.
  expect_near(project_point(c, {0, 0, 0}), {0.25f, -0.5f, project_point(c, {0, 0, 0}).z});
  expect_near(project_point(c, {2, 1, -3}) - project_point(make_gpu_camera(front_camera(), 1.0f), {2, 1, -3}),
              {0.25f, -0.5f, 0.0f});
}

TEST(Projection, ViewportAndDepthRemap) {
  Viewport v;
  v.sx = -0.5f;
  v.sy = 2.0f;
  v.tx = 0.1f;
  v.ty = -0.2f;
  v.z0 = 0.25f;
  v.z1 = 0.75f;
  const PvCamera plain = make_gpu_camera(front_camera(), 1.0f);
  const PvCamera c = make_gpu_camera(front_camera(), 1.0f, v);
  const glm::vec3 p(1.0f, 0.5f, -2.0f);
  const glm::vec3 q = project_point(plain, p);
  expect_near(project_point(c, p), {v.sx * q.x + v.tx, v.sy * q.y + v.ty, v.z0 + (v.z1 - v.z0) * q.z});
}

TEST(Projection, ViewDepthRoundTrip) {
  Viewport v;
  v.z0 = 0.2f;
  v.z1 = 0.9f;
  const PvCamera c = make_gpu_camera(front_camera(), 1.0f, v);
  for (float depth : {1.0f, 2.5f, 5.0f, 10.9f}) {
    const float zs = project_point(c, {0, 0, 5.0f - depth}).z;
    EXPECT_NEAR(glsl::pv_view_depth_from_screen(c, zs), depth, 1e-4f * depth);
  }
}

TEST(Projection, WorldToNdcMatrixMatchesShader) {
  LinearCamera cam = front_camera();
  cam.eye = {1, 2, 6};
  cam.center = {0, 0.5f, 0};
  cam.cop = {0.1f, 0.05f};
  Viewport v{0.8f, -0.6f, 0.1f, 0.2f, 0.1f, 0.9f};
  const PvCamera c = make_gpu_camera(cam, 1.5f, v);
  const glm::mat4 m = world_to_ndc_matrix(c);
  for (glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(0.5f, -0.3f, 1.0f), glm::vec3(-1, 1, -2)}) {
    const glm::vec4 clip = m * glm::vec4(p, 1.0f);
    expect_near(glm::vec3(clip) / clip.w, project_point(c, p) * glm::vec3(1, 1, 1), 1e-4f);
  }
}

TEST(Projection, WorldToCameraLooksDownMinusZ) {
  const LinearCamera cam = front_camera();
  const glm::mat4 m = world_to_camera_matrix(cam);
  expect_near(glm::vec3(m * glm::vec4(0, 0, 0, 1)), {0, 0, -5});
  expect_near(glm::vec3(m * glm::vec4(1, 2, 5, 1)), {1, 2, 0});
}

// One lens formula for every module: canonical zoom (PvCamera::lens.x) and pixels, and back.
TEST(Lens, FocalLengthFromFovAndBack) {
  EXPECT_FLOAT_EQ(focal_from_fov(90.0f), 1.0f);
  EXPECT_NEAR(focal_from_fov(60.0, 480.0), 240.0 / std::tan(glm::radians(30.0)), 1e-9);
  for (double fov : {5.0, 45.0, 90.0, 170.0}) EXPECT_NEAR(fov_from_focal(focal_from_fov(fov, 480.0), 480.0), fov, 1e-9);
  LinearCamera c;
  c.fov_y = 37.0f;
  EXPECT_FLOAT_EQ(make_gpu_camera(c, 1.5f).lens.x, 1.0f / std::tan(glm::radians(18.5f)));
}

}  // namespace
}  // namespace pv
