// Eq. 4's transition shell in the layout: the fall-off samples, the share of them drawn across
// the model's box p_m, the side choice that lowers it and the report's warning.
#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "camera/camera.h"
#include "camera/widget_layout.h"
#include "camera/widget_layout_shell.h"

namespace pv {
namespace {

PvCamera camera_at(glm::vec3 eye, glm::vec3 center) {
  LinearCamera c;
  c.eye = eye;
  c.center = center;
  c.up = glm::vec3(0, 1, 0);
  c.fov_y = 40.0f;
  c.near = 0.1f;
  c.far = 100.0f;
  return make_gpu_camera(c, 1.5f);
}
PvCamera default_camera() { return camera_at({0, 0, 10}, {0, 0, 0}); }

std::vector<glm::vec3> box_corners(glm::vec3 lo, glm::vec3 hi) {
  std::vector<glm::vec3> p;
  for (int i = 0; i < 8; ++i) p.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
  return p;
}
glsl::PvVolume sphere_volume(glm::vec3 c, float r_in, float r_out) {
  glsl::PvVolume v{};
  v.center = glm::vec4(c, 1.0f);
  v.radii = glm::vec4(r_in, r_out, 0.0f, 0.0f);
  return v;
}
// An unwrap of a sphere volume, its local camera looking at the center along `normal`.
LayoutWidget sphere_unwrap(glm::vec3 c, float r_in, float r_out, glm::vec3 normal) {
  LayoutWidget w;
  w.kind = WidgetKind::Unwrap;
  w.volume_points = box_corners(c - glm::vec3(r_out), c + glm::vec3(r_out));
  w.volume = sphere_volume(c, r_in, r_out);
  w.local = camera_at(c + 10.0f * glm::normalize(normal), c);
  return w;
}

const std::vector<glm::vec3> kCube = box_corners({-1, -1, -1}, {1, 1, 1});

TEST(WidgetShell, SamplesLieInTheFallOffOnly) {
  const std::vector<ShellSample> s = shell_samples(sphere_volume({1, 2, 3}, 0.5f, 1.0f));
  ASSERT_GT(s.size(), 1000u);
  for (const ShellSample& q : s) {
    const float r = glm::length(q.point - glm::vec3(1, 2, 3));
    EXPECT_GT(r, 0.5f);
    EXPECT_LT(r, 1.0f);
    EXPECT_GT(q.weight, 0.0f);
    EXPECT_LT(q.weight, 1.0f);
  }
  glsl::PvVolume hard{};
  hard.center = glm::vec4(0, 0, 0, 2);
  hard.axis_x = glm::vec4(1, 0, 0, 0.5f), hard.axis_y = glm::vec4(0, 1, 0, 0.5f), hard.axis_z = glm::vec4(0, 0, 1, 0.5f);
  hard.radii = glm::vec4(0, 0, 0.2f, 1);  // a clipping box: no shell
  EXPECT_TRUE(shell_samples(hard).empty());
  hard.radii.w = 0.0f;  // soft: the samples lie outside the box, within 0.2 of it
  const std::vector<ShellSample> b = shell_samples(hard);
  ASSERT_FALSE(b.empty());
  for (const ShellSample& q : b) {
    const glm::vec3 a = glm::abs(q.point);
    EXPECT_GT(std::max(a.x, std::max(a.y, a.z)), 0.5f);
  }
  EXPECT_TRUE(shell_samples(glsl::PvVolume{}).empty());
}

TEST(WidgetShell, CoverIsZeroWhenNothingMovesAndGrowsAcrossTheModel) {
  const PvCamera D = default_camera();
  const std::vector<ShellSample> s = shell_samples(sphere_volume({-0.8f, 0, 0}, 0.1f, 0.3f));
  const ScreenBox model{glm::vec2(project_point(D, {-1, -1, 1})), glm::vec2(project_point(D, {1, 1, 1}))};
  const ScreenBox own{glm::vec2(project_point(D, {-1.1f, -0.3f, 0.3f})), glm::vec2(project_point(D, {-0.5f, 0.3f, 0.3f}))};
  const SurfaceDepth none = surface_depth(D, {}, model);  // no surface: everything inside p_m counts
  EXPECT_EQ(shell_cover(D, D, s, none, own, 0.05f), 0.0f);  // the local camera is D: drawn in place
  PvCamera right = D, left = D;
  right.cop.x = 1.5f / D.viewport.x;  // the destination 1.5 to the right: the band crosses p_m
  left.cop.x = -1.5f / D.viewport.x;  // to the left: it leaves p_m at once
  const float across = shell_cover(D, right, s, none, own, 0.05f);
  EXPECT_GT(across, 0.2f);  // measured 0.27
  EXPECT_LT(shell_cover(D, left, s, none, own, 0.05f), 0.05f);
  // A wall at z = 0.9, in front of the volume (z = 0): the band is hidden behind it; the same wall
  // behind the volume (z = -0.9) leaves it in front.
  std::vector<glm::vec3> front, back;
  for (int i = 0; i <= 100; ++i)
    for (int j = 0; j <= 100; ++j) {
      front.push_back({-1.0f + 0.02f * i, -1.0f + 0.02f * j, 0.9f});
      back.push_back({-1.0f + 0.02f * i, -1.0f + 0.02f * j, -0.9f});
    }
  EXPECT_EQ(shell_cover(D, right, s, surface_depth(D, front, model), own, 0.05f), 0.0f);
  EXPECT_GT(shell_cover(D, right, s, surface_depth(D, back, model), own, 0.05f), 0.5f * across);
}

// A volume at p_m's left face, p_m centred (equal room: the old tie went right): the shell check
// puts the destination on the left; forced to the right the band crosses p_m and the report warns.
TEST(WidgetShell, TheSideTheVolumeIsNearerToIsChosenElseAWarning) {
  const std::vector<LayoutWidget> w = {sphere_unwrap({-1.0f, 0, 0}, 0.15f, 0.3f, {-1, 0, 0})};
  const LayoutResult near = layout_destinations(default_camera(), kCube, w);
  EXPECT_EQ(near.widgets[0].placement, Placement::Left);
  EXPECT_LT(near.widgets[0].shell_cover, 0.1f);
  EXPECT_TRUE(near.warnings.empty());
  LayoutOptions tie_right;
  tie_right.shell_side = false;
  const LayoutResult far = layout_destinations(default_camera(), kCube, w, tie_right);
  EXPECT_EQ(far.widgets[0].placement, Placement::Right);
  EXPECT_GT(far.widgets[0].shell_cover, 0.1f);
  ASSERT_EQ(far.warnings.size(), 1u);
  EXPECT_NE(far.warnings[0].find("widget 0 (unwrap): "), std::string::npos) << far.warnings[0];
  EXPECT_NE(far.warnings[0].find("fall-off shell"), std::string::npos) << far.warnings[0];
  const nlohmann::json report = nlohmann::json::parse(layout_report(far));
  EXPECT_NEAR(report["widgets"][0]["shell_cover"].get<float>(), far.widgets[0].shell_cover, 1e-6f);
  EXPECT_EQ(report["warnings"].size(), 1u);
}

}  // namespace
}  // namespace pv
