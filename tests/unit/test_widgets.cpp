// The widgets paper's math on the CPU twin (shaders/widgets.glsl and lib/camera/widget_cameras):
// eq. 3's fall-off, eq. 4's weights with nesting, clipping's hard assignment, and the unwrap
// and fish-eye cameras.
#include <gtest/gtest.h>

#include "camera/singh.h"
#include "camera/widget_cameras.h"

namespace pv {
namespace {

PvVolume sphere(glm::vec3 c, float r_in, float r_out, int parent = 0) {
  PvVolume v{};
  v.center = glm::vec4(c, 1.0f);
  v.radii = glm::vec4(r_in, r_out, 0.0f, 0.0f);
  v.relation = glm::ivec4(parent, 0, 0, 0);
  return v;
}

PvVolume box(glm::vec3 c, glm::vec3 half, float falloff, bool hard) {
  PvVolume v{};
  v.center = glm::vec4(c, 2.0f);
  v.radii = glm::vec4(0.0f, 0.0f, falloff, hard ? 1.0f : 0.0f);
  v.axis_x = glm::vec4(1, 0, 0, half.x);
  v.axis_y = glm::vec4(0, 1, 0, half.y);
  v.axis_z = glm::vec4(0, 0, 1, half.z);
  return v;
}

struct Rig {
  PvSingh singh{};
  PvWidgetBlock widgets{};
};

Rig rig(std::initializer_list<PvVolume> volumes) {
  Rig r;
  int i = 1;
  for (const PvVolume& v : volumes) r.widgets.volumes[i++] = v;
  r.singh.setup = glm::ivec4(i, 0, 1, 0);
  return r;
}

float w(const Rig& r, glm::vec3 q, int i) {
  return glsl::pv_weight_at(glsl::pv_widget_weights(r.singh, r.widgets, q), i);
}

TEST(Widgets, FalloffIsEq3) {
  EXPECT_FLOAT_EQ(glsl::pv_falloff(0.0f), 1.0f);
  EXPECT_FLOAT_EQ(glsl::pv_falloff(0.5f), 0.5625f);  // (0.25 - 1)^2
  EXPECT_FLOAT_EQ(glsl::pv_falloff(1.0f), 0.0f);
  const PvVolume v = sphere({0, 0, 0}, 1.0f, 2.0f);
  EXPECT_FLOAT_EQ(glsl::pv_volume_weight(v, {0.5f, 0, 0}), 1.0f);
  EXPECT_FLOAT_EQ(glsl::pv_volume_weight(v, {1.5f, 0, 0}), 0.5625f);
  EXPECT_FLOAT_EQ(glsl::pv_volume_weight(v, {3.0f, 0, 0}), 0.0f);
  // Continuous at r_in and r_out.
  EXPECT_NEAR(glsl::pv_volume_weight(v, {1.0f - 1e-4f, 0, 0}), glsl::pv_volume_weight(v, {1.0f + 1e-4f, 0, 0}), 1e-6f);
  EXPECT_NEAR(glsl::pv_volume_weight(v, {2.0f - 1e-3f, 0, 0}), glsl::pv_volume_weight(v, {2.0f + 1e-3f, 0, 0}), 1e-5f);
  // A box: 1 inside, g(distance / width) outside.
  const PvVolume b = box({0, 0, 0}, {1, 1, 1}, 0.5f, false);
  EXPECT_FLOAT_EQ(glsl::pv_volume_weight(b, {0.9f, 0.9f, 0.9f}), 1.0f);
  EXPECT_FLOAT_EQ(glsl::pv_volume_weight(b, {1.25f, 0, 0}), 0.5625f);
  EXPECT_FLOAT_EQ(glsl::pv_volume_weight(b, {1.6f, 0, 0}), 0.0f);
}

TEST(Widgets, Eq4WeightsAndNormalisation) {
  const Rig r = rig({sphere({0, 0, 0}, 1, 2), sphere({1, 0, 0}, 1, 2)});
  // Outside every volume: the default camera alone, exactly.
  EXPECT_EQ(w(r, {10, 0, 0}, 0), 1.0f);
  EXPECT_EQ(w(r, {10, 0, 0}, 1), 0.0f);
  // Inside one only: (1 - w) on the default camera.
  const glm::vec3 q(-1.5f, 0, 0);
  EXPECT_FLOAT_EQ(w(r, q, 1), 0.5625f);
  EXPECT_FLOAT_EQ(w(r, q, 0), 1.0f - 0.5625f);
  // Inside both (sum 2 > 1): divided by the sum, the default camera gets nothing.
  EXPECT_FLOAT_EQ(w(r, {0.5f, 0, 0}, 1), 0.5f);
  EXPECT_FLOAT_EQ(w(r, {0.5f, 0, 0}, 2), 0.5f);
  EXPECT_FLOAT_EQ(w(r, {0.5f, 0, 0}, 0), 0.0f);
}

TEST(Widgets, ChildTakesItsShareFromItsParent) {
  // Camera 2 is the child of camera 1 (its default camera), inside camera 1's r_in.
  const Rig r = rig({sphere({0, 0, 0}, 2, 3), sphere({0, 0, 0}, 0.5f, 1.0f, 1)});
  EXPECT_FLOAT_EQ(w(r, {0.2f, 0, 0}, 2), 1.0f);  // the child's core: all the child's
  EXPECT_FLOAT_EQ(w(r, {0.2f, 0, 0}, 1), 0.0f);
  EXPECT_FLOAT_EQ(w(r, {0.75f, 0, 0}, 2), 0.5625f);  // the child's shell: blended with the parent
  EXPECT_FLOAT_EQ(w(r, {0.75f, 0, 0}, 1), 1.0f - 0.5625f);
  EXPECT_FLOAT_EQ(w(r, {0.75f, 0, 0}, 0), 0.0f);    // the default camera has no part inside r_in
  EXPECT_FLOAT_EQ(w(r, {2.5f, 0, 0}, 1), 0.5625f);  // outside the child: parent and default
  EXPECT_FLOAT_EQ(w(r, {2.5f, 0, 0}, 2), 0.0f);
}

TEST(Widgets, ClippingIsAHardAssignment) {
  const Rig r = rig({box({0, 0, 0}, {1, 1, 1}, 0.0f, true)});
  for (float x = -2.0f; x <= 2.0f; x += 0.05f) {
    const float w1 = w(r, {x, 0.3f, -0.2f}, 1);
    EXPECT_TRUE(w1 == 0.0f || w1 == 1.0f) << x;
    EXPECT_EQ(w1 + w(r, {x, 0.3f, -0.2f}, 0), 1.0f);
    EXPECT_EQ(glsl::pv_hard_group(r.singh, r.widgets, {x, 0.3f, -0.2f}), w1 == 1.0f ? 1.0f : 0.0f);
  }
}

PvCamera default_camera() {
  LinearCamera c;
  c.eye = {0.5f, 1.0f, 6.0f};
  c.center = {0, 0, 0};
  c.fov_y = 40.0f;
  return make_gpu_camera(c, 1.5f);
}

TEST(Widgets, FisheyeKeepsTheCenterAndMagnifiesByM) {
  const PvCamera d = default_camera();
  const glm::vec3 c(0.8f, 0.4f, 0.5f);
  for (float m : {0.5f, 2.0f, 4.0f}) {
    const PvCamera f = fisheye_camera(d, c, m);
    EXPECT_LT(glm::length(glm::vec2(project_point(f, c)) - glm::vec2(project_point(d, c))), 1e-5f) << m;
    // A small offset across the view at the center's depth grows m times on screen.
    const glm::vec3 offset = 1e-3f * glm::vec3(d.right);
    const float before = glm::length(glm::vec2(project_point(d, c + offset)) - glm::vec2(project_point(d, c)));
    const float after = glm::length(glm::vec2(project_point(f, c + offset)) - glm::vec2(project_point(f, c)));
    EXPECT_NEAR(after / before, m, 1e-2f * m) << m;
  }
}

TEST(Widgets, UnwrapLooksAgainstTheNormalFromTheSameDistance) {
  const PvCamera d = default_camera();
  const glm::vec3 c(0.3f, 0.2f, -0.5f), n = glm::normalize(glm::vec3(0.2f, 0.1f, -1.0f));
  const PvCamera u = unwrap_camera(d, c, n);
  EXPECT_LT(glm::length(glm::vec3(u.forward) + n), 1e-6f);
  EXPECT_NEAR(glm::length(glm::vec3(u.eye) - c), glm::length(glm::vec3(d.eye) - c), 1e-5f);
  EXPECT_LT(glm::length(glm::vec2(project_point(u, c))), 1e-6f);  // the center in the middle (no cop yet)
  EXPECT_NEAR(glm::dot(glm::vec3(u.up), glm::vec3(u.forward)), 0.0f, 1e-6f);
  EXPECT_GT(glm::dot(glm::vec3(u.up), glm::vec3(d.up)), 0.5f);  // the default camera's up, made orthogonal
}

}  // namespace
}  // namespace pv
