// Singh's blend (shaders/singh.glsl through its CPU twin): influences give the paper's drop-offs,
// weight 1 on camera k is camera k, equal weights on two cameras are the half-way camera, and
// the quaternion blend takes the short way.
#include <gtest/gtest.h>

#include <cmath>

#include "camera/singh.h"

namespace pv {
namespace {

constexpr float kAspect = 1.5f;

PvCamera camera_at(glm::vec3 eye, glm::vec3 center, float fov_y, Viewport viewport = {}) {
  LinearCamera c;
  c.eye = eye;
  c.center = center;
  c.fov_y = fov_y;
  c.near = 0.1f;
  c.far = 50.0f;
  return make_gpu_camera(c, kAspect, viewport);
}

PvWeights weights_of(std::initializer_list<float> values) {
  PvWeights w{};
  int i = 0;
  for (float v : values) {
    w.w[i / 4][i % 4] = v;
    ++i;
  }
  return w;
}

struct Rig {
  PvSingh singh{};
  void add(const PvCamera& c) {
    const int n = singh.setup.x++;
    singh.cameras[n] = c;
    singh.rotations[n] = camera_rotation(c);
  }
  const PvCamera& camera(int i) const { return singh.cameras[i]; }
  glm::vec3 project(const PvWeights& w, glm::vec3 p, int master = 0) {
    singh.setup.y = master;
    return project_point(glsl::pv_blend_cameras(singh, w), p);
  }
};

const glm::vec3 kPoints[] = {{0, 0, 0}, {0.5f, -0.3f, 0.2f}, {-1, 1, -1}, {0.2f, 0.8f, 1.5f}};

void expect_near(glm::vec3 a, glm::vec3 b, float eps) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

TEST(SinghBlend, WeightOneOnCameraKIsCameraK) {
  Rig rig;
  rig.add(camera_at({4, 1, 5}, {0, 0, 0}, 40));
  rig.add(camera_at({-3, 2, 4}, {0.5f, 0, 0}, 55, Viewport{0.5f, 0.8f, -0.3f, 0.1f, 0.2f, 0.7f}));
  rig.add(camera_at({0, 6, 1}, {0, 0, 0}, 30));
  for (int k = 0; k < 3; ++k) {
    PvWeights w{};
    w.w[0][k] = 1.0f;
    for (glm::vec3 p : kPoints) {
      expect_near(rig.project(w, p), project_point(rig.camera(k), p), 1e-5f);
      expect_near(glsl::pv_blend_points(rig.singh, w, p), project_point(rig.camera(k), p), 1e-6f);
    }
  }
}

TEST(SinghBlend, EqualWeightsAreTheHalfWayCamera) {
  // Two cameras on a circle round the y axis, both looking at the origin, with different
  // fields of view and viewports: the half-way camera sits at the chord's midpoint, looks at
  // the origin, has the mean zoom 1/tan(fov/2) and the mean viewport (the paper's Fig. 4).
  const float a = glm::radians(35.0f), r = 5.0f;
  const Viewport v1{0.5f, 0.5f, -0.5f, 0.0f, 0.0f, 1.0f}, v2{0.5f, 0.5f, 0.5f, 0.2f, 0.2f, 0.8f};
  Rig rig;
  rig.add(camera_at({r * std::sin(a), 0, r * std::cos(a)}, {0, 0, 0}, 40, v1));
  rig.add(camera_at({-r * std::sin(a), 0, r * std::cos(a)}, {0, 0, 0}, 60, v2));
  const float zoom = 0.5f * (1.0f / std::tan(glm::radians(20.0f)) + 1.0f / std::tan(glm::radians(30.0f)));
  const Viewport mid{0.5f, 0.5f, 0.0f, 0.1f, 0.1f, 0.9f};
  const PvCamera halfway =
      camera_at({0, 0, r * std::cos(a)}, {0, 0, 0}, glm::degrees(2.0f * std::atan(1.0f / zoom)), mid);
  for (glm::vec3 p : kPoints) expect_near(rig.project(weights_of({0.5f, 0.5f}), p), project_point(halfway, p), 1e-5f);
}

TEST(SinghBlend, QuaternionBlendTakesTheShortWay) {
  Rig rig;
  rig.add(camera_at({4, 1, 5}, {0, 0, 0}, 40));
  rig.add(camera_at({-3, 2, 4}, {0, 0, 0}, 40));
  const glm::vec3 expected = rig.project(weights_of({0.3f, 0.7f}), {0.2f, 0.1f, 0.3f});
  // q and -q are the same rotation: flipping one camera's sign must not change the blend.
  rig.singh.rotations[1] = -rig.singh.rotations[1];
  expect_near(rig.project(weights_of({0.3f, 0.7f}), {0.2f, 0.1f, 0.3f}), expected, 1e-5f);
  rig.singh.rotations[0] = -rig.singh.rotations[0];
  expect_near(rig.project(weights_of({0.3f, 0.7f}), {0.2f, 0.1f, 0.3f}, 1), expected, 1e-5f);
}

TEST(SinghBlend, RotationOfACameraRebuildsItsBasis) {
  const PvCamera c = camera_at({3, -2, 4}, {0.5f, 1, 0}, 40);
  const glm::vec4 q = camera_rotation(c);
  expect_near(glsl::pv_rotate(q, {1, 0, 0}), glm::vec3(c.right), 1e-6f);
  expect_near(glsl::pv_rotate(q, {0, 1, 0}), glm::vec3(c.up), 1e-6f);
  expect_near(glsl::pv_rotate(q, {0, 0, -1}), glm::vec3(c.forward), 1e-6f);
}

TEST(SinghInfluence, PositionalDropOff) {
  const PvCamera c = camera_at({0, 0, 5}, {0, 0, 0}, 40);
  PvInfluence f{};
  f.center = {0, 0, 0, 0.0f};               // no base weight
  f.positional = {2.0f, 4.0f, 2.0f, 1.0f};  // I = 2, R = 4, k = 2
  EXPECT_FLOAT_EQ(glsl::pv_raw_weight(c, f, {0, 0, 0}, 0), 2.0f);
  EXPECT_FLOAT_EQ(glsl::pv_raw_weight(c, f, {0, 2, 0}, 0), 2.0f * 0.25f);  // d = R/2: I (1/2)^2
  EXPECT_FLOAT_EQ(glsl::pv_raw_weight(c, f, {0, 0, 4}, 0), 0.0f);          // d = R
  EXPECT_FLOAT_EQ(glsl::pv_raw_weight(c, f, {9, 0, 0}, 0), 0.0f);
}

TEST(SinghInfluence, DirectionalDropOffIsPrismatic) {
  const PvCamera c = camera_at({0, 0, 5}, {0, 0, 0}, 90);  // tan(fov_y / 2) = 1, tan(fov_x / 2) = 1.5
  PvInfluence f{};
  f.directional = {1.0f, 1.0f, 1.0f, 1.0f};                                  // I = 1, R = 1 (the frustum's edge), k = 1
  EXPECT_FLOAT_EQ(glsl::pv_raw_weight(c, f, {0, 0, 0}, 0), 1.0f);            // on the axis
  EXPECT_NEAR(glsl::pv_raw_weight(c, f, {0, 2.5f, 0}, 0), 0.5f, 1e-6f);      // half-way to the top edge
  EXPECT_NEAR(glsl::pv_raw_weight(c, f, {3.75f, 0, 0}, 0), 0.5f, 1e-6f);     // half-way to the right edge
  EXPECT_NEAR(glsl::pv_raw_weight(c, f, {3.75f, 2.5f, 0}, 0), 0.5f, 1e-6f);  // a corner of the same square iso-line
  EXPECT_FLOAT_EQ(glsl::pv_raw_weight(c, f, {0, 5, 0}, 0), 0.0f);            // the edge
  EXPECT_FLOAT_EQ(glsl::pv_raw_weight(c, f, {0, 0, 6}, 0), 0.0f);            // behind the camera
}

TEST(SinghInfluence, BasePaintedAndNormalisation) {
  std::array<PvCamera, kMaxCameras> cams{};
  std::array<PvInfluence, kMaxCameras> inf{};
  cams[0] = cams[1] = cams[2] = camera_at({0, 0, 5}, {0, 0, 0}, 40);
  inf[0].center.w = 1.0f;                     // base 1
  inf[1].painted = {2.0f, 0.0f, 0.0f, 1.0f};  // 2 x painted value
  inf[2].center.w = 0.5f;
  const PvWeights w = camera_weights(cams, inf, 3, 0, {0, 0, 0}, {0.0f, 0.75f, 0.0f});
  // raw 1, 1.5, 0.5 -> 1/3, 1/2, 1/6
  EXPECT_FLOAT_EQ(glsl::pv_weight_at(w, 0), 1.0f / 3.0f);
  EXPECT_FLOAT_EQ(glsl::pv_weight_at(w, 1), 0.5f);
  EXPECT_FLOAT_EQ(glsl::pv_weight_at(w, 2), 1.0f / 6.0f);
  // Nothing influences the point: the master camera takes it.
  const std::array<PvInfluence, kMaxCameras> none{};
  const PvWeights m = camera_weights(cams, none, 3, 2, {0, 0, 0});
  EXPECT_FLOAT_EQ(glsl::pv_weight_at(m, 2), 1.0f);
  EXPECT_FLOAT_EQ(glsl::pv_weight_at(m, 0) + glsl::pv_weight_at(m, 1), 0.0f);
}

}  // namespace
}  // namespace pv
