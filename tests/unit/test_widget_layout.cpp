// Automatic destination areas (widgets paper, sections 6.2, 7.1, 10): every box is re-projected
// here with project_point and checked against the screen, the model's box p_m and each other.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <nlohmann/json.hpp>

#include "camera/camera.h"
#include "camera/widget_layout.h"
#include "core/error.h"

namespace pv {
namespace {

constexpr float kAspect = 1.5f;
constexpr float kEps = 1e-4f;

PvCamera camera_at(glm::vec3 eye, glm::vec3 center, float fov_y = 40.0f) {
  LinearCamera c;
  c.eye = eye;
  c.center = center;
  c.up = std::abs(glm::normalize(center - eye).y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  c.fov_y = fov_y;
  c.near = 0.1f;
  c.far = 100.0f;
  return make_gpu_camera(c, kAspect);
}

PvCamera default_camera() { return camera_at({0, 0, 10}, {0, 0, 0}); }

std::vector<glm::vec3> box_corners(glm::vec3 lo, glm::vec3 hi) {
  std::vector<glm::vec3> p;
  for (int i = 0; i < 8; ++i) p.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
  return p;
}
glm::vec3 mean(const std::vector<glm::vec3>& p) {
  glm::vec3 s(0.0f);
  for (const glm::vec3& q : p) s += q;
  return s / static_cast<float>(p.size());
}

// Our own projection of the points' box.
ScreenBox screen_box(const PvCamera& camera, const std::vector<glm::vec3>& points) {
  ScreenBox b{glm::vec2(1e30f), glm::vec2(-1e30f)};
  for (const glm::vec3& p : points) {
    const glm::vec2 s(project_point(camera, p));
    b.min = glm::min(b.min, s);
    b.max = glm::max(b.max, s);
  }
  return b;
}
bool on_screen(const ScreenBox& b) {
  return b.min.x >= -1.0f && b.min.y >= -1.0f && b.max.x <= 1.0f && b.max.y <= 1.0f;
}
bool disjoint(const ScreenBox& a, const ScreenBox& b) {
  return a.max.x <= b.min.x + kEps || b.max.x <= a.min.x + kEps || a.max.y <= b.min.y + kEps ||
         b.max.y <= a.min.y + kEps;
}
float center_y(const ScreenBox& b) { return 0.5f * (b.min.y + b.max.y); }

// An unwrap widget on a volume box: its local camera looks at the volume's center along `normal`
// from the default camera's distance (10), as section 6.3 builds C_rot.
LayoutWidget unwrap_widget(glm::vec3 lo, glm::vec3 hi, glm::vec3 normal, float distance = 10.0f) {
  LayoutWidget w;
  w.kind = WidgetKind::Unwrap;
  w.volume_points = box_corners(lo, hi);
  const glm::vec3 c = mean(w.volume_points);
  w.local = camera_at(c + distance * glm::normalize(normal), c);
  return w;
}
// A clipping widget: its local camera is the default camera (section 7.2), own cop and zoom.
LayoutWidget clip_widget(glm::vec3 lo, glm::vec3 hi) {
  LayoutWidget w;
  w.kind = WidgetKind::Clip;
  w.volume_points = box_corners(lo, hi);
  w.local = default_camera();
  return w;
}

// The checks every automatic top-level destination must pass, with our own projections.
void expect_placed_clear(const LayoutResult& r, const std::vector<glm::vec3>& model,
                         const std::vector<LayoutWidget>& widgets, size_t k) {
  const ScreenBox pm = screen_box(r.default_camera, model);
  const ScreenBox pv = screen_box(r.widgets[k].local, widgets[k].volume_points);
  EXPECT_TRUE(on_screen(pv)) << "widget " << k << ": [" << pv.min.x << ", " << pv.max.x << "] x [" << pv.min.y << ", "
                             << pv.max.y << "]";
  EXPECT_TRUE(disjoint(pv, pm)) << "widget " << k << " overlaps p_m";
  EXPECT_TRUE(r.widgets[k].fits) << "widget " << k;
  EXPECT_NEAR(pv.min.x, r.widgets[k].box.min.x, kEps);
  EXPECT_NEAR(pv.max.y, r.widgets[k].box.max.y, kEps);
}

const std::vector<glm::vec3> kCube = box_corners({-1, -1, -1}, {1, 1, 1});

TEST(WidgetLayout, UnwrapBesideTheModelOnScreenAndClear) {
  const std::vector<LayoutWidget> w = {unwrap_widget({0.8f, -0.2f, -0.2f}, {1.2f, 0.2f, 0.2f}, {1, 0, 0})};
  const LayoutResult r = layout_destinations(default_camera(), kCube, w);
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(r.steps, 0);
  expect_placed_clear(r, kCube, w, 0);
  // The default camera was not touched: it had room.
  const PvCamera d = default_camera();
  EXPECT_EQ(std::memcmp(&r.default_camera, &d, sizeof(PvCamera)), 0);
  // Zoom of the local camera untouched; a margin kept from p_m.
  EXPECT_EQ(r.widgets[0].local.lens.x, w[0].local.lens.x);
  const ScreenBox pm = screen_box(r.default_camera, kCube);
  EXPECT_NEAR(r.widgets[0].box.min.x - pm.max.x, LayoutOptions{}.margin, kEps);
  // Vertically at the default camera's view of the volume center.
  EXPECT_NEAR(center_y(r.widgets[0].box), project_point(default_camera(), mean(w[0].volume_points)).y, kEps);
}

TEST(WidgetLayout, TheSideWithMoreRoomIsChosen) {
  for (float shift : {-3.0f, 3.0f}) {
    const std::vector<glm::vec3> model = box_corners({shift - 1, -1, -1}, {shift + 1, 1, 1});
    const std::vector<LayoutWidget> w = {
        unwrap_widget({shift - 0.2f, -0.2f, 0.8f}, {shift + 0.2f, 0.2f, 1.2f}, {0, 0, 1}),
        clip_widget({shift - 0.5f, -0.5f, -0.5f}, {shift + 0.5f, 0.5f, 0.5f})};
    const LayoutResult r = layout_destinations(default_camera(), model, w);
    const ScreenBox pm = screen_box(r.default_camera, model);
    const bool right = shift < 0.0f;  // the model on the left leaves more room on the right
    EXPECT_EQ(r.steps, 0);            // and that room suffices: the default camera stays
    for (size_t k = 0; k < w.size(); ++k) {
      expect_placed_clear(r, model, w, k);
      EXPECT_EQ(r.widgets[k].placement, right ? Placement::Right : Placement::Left) << shift;
      if (right)
        EXPECT_GE(r.widgets[k].box.min.x, pm.max.x);
      else
        EXPECT_LE(r.widgets[k].box.max.x, pm.min.x);
    }
  }
}

// Fig. 11: the model fills most of the screen, so the first placement is off screen; panning and
// zooming out the default camera fixes it while the clipped volume keeps its scale.
const std::vector<glm::vec3> kWideModel = box_corners({-4.2f, -2, -1}, {4.2f, 2, 1});

TEST(WidgetLayout, Fig11FirstPlacementOffScreenPanAndZoomOutFixIt) {
  const std::vector<LayoutWidget> w = {clip_widget({-1, -1, -0.5f}, {1, 1, 0.5f})};
  LayoutOptions no_steps;
  no_steps.max_steps = 0;
  const LayoutResult first = layout_destinations(default_camera(), kWideModel, w, no_steps);
  EXPECT_FALSE(on_screen(screen_box(first.widgets[0].local, w[0].volume_points)));
  EXPECT_FALSE(first.widgets[0].fits);
  ASSERT_EQ(first.warnings.size(), 1u);
  EXPECT_EQ(first.warnings[0], "widget 0 (clip): no placement fits on screen and clear of the model after 0 steps");

  const LayoutResult r = layout_destinations(default_camera(), kWideModel, w);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings[0];
  expect_placed_clear(r, kWideModel, w, 0);
  EXPECT_GT(r.steps, 1);  // at least one pan and one zoom
  EXPECT_LT(r.default_camera.lens.x, default_camera().lens.x);
  EXPECT_LT(r.default_camera.cop.x, 0.0f);                        // the model moved left, away from the crowded right
  EXPECT_EQ(r.widgets[0].local.lens.x, default_camera().lens.x);  // the volume keeps its scale
  EXPECT_TRUE(on_screen(screen_box(r.default_camera, kWideModel)));  // the model is seen whole too
}

TEST(WidgetLayout, FisheyeStaysInPlaceWhenTheDefaultCameraZoomsOut) {
  std::vector<LayoutWidget> w = {clip_widget({-1, -1, -0.5f}, {1, 1, 0.5f})};
  // Eq. 2: dolly by f_d (1 - 1/m) along the view direction, cop so that C stays where D shows it.
  const glm::vec3 c(2.0f, 1.0f, 1.0f);
  const float m = 2.0f, fd = 9.0f;
  LayoutWidget fish;
  fish.kind = WidgetKind::Fisheye;
  fish.volume_points = box_corners(c - 0.3f, c + 0.3f);
  fish.local = camera_at(glm::vec3(0, 0, 10 - fd * (1 - 1 / m)), {0, 0, 0});
  w.push_back(fish);
  const LayoutResult r = layout_destinations(default_camera(), kWideModel, w);
  ASSERT_GT(r.steps, 0);
  EXPECT_EQ(r.widgets[1].placement, Placement::InPlace);
  const glm::vec3 at_d = project_point(r.default_camera, c), at_fish = project_point(r.widgets[1].local, c);
  EXPECT_NEAR(at_fish.x, at_d.x, kEps);
  EXPECT_NEAR(at_fish.y, at_d.y, kEps);
  EXPECT_NEAR(r.widgets[1].local.lens.x / fish.local.lens.x, r.default_camera.lens.x / default_camera().lens.x, 1e-6f);
}

TEST(WidgetLayout, ClippingSectionsStackedOnOneSideWithoutOverlap) {
  const std::vector<glm::vec3> model = box_corners({-2, -3, -1}, {2, 3, 1});
  std::vector<LayoutWidget> w;
  for (int i = 0; i < 3; ++i)  // slabs 1.2 high, 1.0 apart: about 1.3 canonical units stacked
    w.push_back(clip_widget({-1.5f, 1.6f - 2.2f * i, -1}, {1.5f, 2.8f - 2.2f * i, 1}));
  const LayoutResult r = layout_destinations(default_camera(), model, w);
  EXPECT_TRUE(r.warnings.empty());
  for (size_t k = 0; k < w.size(); ++k) {
    expect_placed_clear(r, model, w, k);
    EXPECT_EQ(r.widgets[k].placement, Placement::Right);
    EXPECT_EQ(r.widgets[k].local.lens.x, default_camera().lens.x);  // fitted without zooming
    for (size_t q = 0; q < k; ++q) {
      EXPECT_TRUE(disjoint(r.widgets[k].box, r.widgets[q].box)) << k << " " << q;
      EXPECT_LT(r.widgets[k].box.max.y, r.widgets[q].box.min.y);  // widget order, top to bottom
    }
  }
}

TEST(WidgetLayout, TallClippingStackZoomedOutToFitTheScreenHeight) {
  const std::vector<glm::vec3> model = box_corners({-2, -3, -1}, {2, 3, 1});
  std::vector<LayoutWidget> w;
  for (int i = 0; i < 3; ++i)  // three full-height columns: 3 x 1.83 is taller than the screen
    w.push_back(clip_widget({-2.0f + 1.33f * i, -3, -1}, {-0.67f + 1.33f * i, 3, 1}));
  const LayoutResult r = layout_destinations(default_camera(), model, w);
  EXPECT_TRUE(r.warnings.empty());
  for (size_t k = 0; k < w.size(); ++k) {
    expect_placed_clear(r, model, w, k);
    EXPECT_LT(r.widgets[k].local.lens.x, 0.6f * default_camera().lens.x);
    EXPECT_EQ(r.widgets[k].local.lens.x, r.widgets[0].local.lens.x);  // one factor for all
    for (size_t q = 0; q < k; ++q) EXPECT_TRUE(disjoint(r.widgets[k].box, r.widgets[q].box));
  }
}

// Three unwrap widgets along a coil, chained 0 <- 1 <- 2: adjacent boxes in chain order.
std::vector<LayoutWidget> chain_of_three(float shift) {
  std::vector<LayoutWidget> w;
  for (int i = 0; i < 3; ++i) {
    const float x = shift - 0.6f + 0.6f * i;
    w.push_back(unwrap_widget({x - 0.25f, -0.3f, 0.7f}, {x + 0.25f, 0.3f, 1.2f}, {0.3f * (i - 1), 0, 1}));
    w.back().chain = i - 1;
  }
  return w;
}

TEST(WidgetLayout, ChainedWidgetsFollowEachOtherOutward) {
  for (float shift : {-3.0f, 3.0f}) {
    const std::vector<glm::vec3> model = box_corners({shift - 1, -1, -1}, {shift + 1, 1, 1});
    const std::vector<LayoutWidget> w = chain_of_three(shift);
    const LayoutResult r = layout_destinations(default_camera(), model, w);
    EXPECT_TRUE(r.warnings.empty());
    const bool right = shift < 0.0f;
    EXPECT_EQ(r.widgets[0].placement, right ? Placement::Right : Placement::Left);
    for (size_t k = 0; k < w.size(); ++k) expect_placed_clear(r, model, w, k);
    for (size_t k = 1; k < w.size(); ++k) {
      const ScreenBox prev = screen_box(r.widgets[k - 1].local, w[k - 1].volume_points);
      const ScreenBox next = screen_box(r.widgets[k].local, w[k].volume_points);
      EXPECT_EQ(r.widgets[k].placement, Placement::Chained);
      if (right)
        EXPECT_NEAR(next.min.x, prev.max.x, kEps) << k;
      else
        EXPECT_NEAR(next.max.x, prev.min.x, kEps) << k;
      EXPECT_NEAR(center_y(next), center_y(prev), kEps);
    }
  }
}

TEST(WidgetLayout, ChainMustFitAsAWholeSoTheDefaultCameraMakesRoom) {
  const std::vector<LayoutWidget> w = chain_of_three(0.0f);
  const LayoutResult alone = layout_destinations(default_camera(), kWideModel, {w[0]});
  const LayoutResult chained = layout_destinations(default_camera(), kWideModel, w);
  for (size_t k = 0; k < w.size(); ++k) expect_placed_clear(chained, kWideModel, w, k);
  EXPECT_GT(chained.steps, alone.steps);
  EXPECT_LT(chained.default_camera.lens.x, alone.default_camera.lens.x);
}

TEST(WidgetLayout, FixedDestinationsHonouredExactly) {
  std::vector<LayoutWidget> w = {unwrap_widget({0.8f, -0.2f, -0.2f}, {1.2f, 0.2f, 0.2f}, {1, 0, 0}),
                                 clip_widget({-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f})};
  w[0].automatic = false;
  w[0].fixed_center = {0.6f, -0.5f};
  w[0].fixed_scale = 1.5f;
  w[1].automatic = false;
  w[1].fixed_center = {-0.7f, 0.8f};
  w[1].fixed_scale = 0.5f;
  const LayoutResult r = layout_destinations(default_camera(), kWideModel, w);
  EXPECT_EQ(r.steps, 0);  // fixed destinations never move the default camera
  for (size_t k = 0; k < w.size(); ++k) {
    EXPECT_EQ(r.widgets[k].placement, Placement::Fixed);
    const glm::vec3 c = project_point(r.widgets[k].local, mean(w[k].volume_points));
    EXPECT_NEAR(c.x, w[k].fixed_center.x, 1e-5f);
    EXPECT_NEAR(c.y, w[k].fixed_center.y, 1e-5f);
    EXPECT_EQ(r.widgets[k].local.lens.x, w[k].local.lens.x * w[k].fixed_scale);
  }
}

TEST(WidgetLayout, AutomaticWidgetChainedAfterAFixedOneFollowsIt) {
  std::vector<LayoutWidget> w = chain_of_three(0.0f);
  w[0].automatic = false;
  w[0].fixed_center = {-0.8f, 0.7f};
  const LayoutResult r = layout_destinations(default_camera(), kCube, w);
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(r.steps, 0);
  for (size_t k = 1; k < w.size(); ++k) {
    const ScreenBox prev = screen_box(r.widgets[k - 1].local, w[k - 1].volume_points);
    const ScreenBox next = screen_box(r.widgets[k].local, w[k].volume_points);
    EXPECT_EQ(r.widgets[k].placement, Placement::Chained);
    EXPECT_NEAR(next.min.x, prev.max.x, kEps) << k;
    EXPECT_NEAR(center_y(next), center_y(prev), kEps);
  }
}

TEST(WidgetLayout, VolumeBehindItsCameraIsNotLaidOut) {
  std::vector<LayoutWidget> w = {unwrap_widget({0.8f, -0.2f, -0.2f}, {1.2f, 0.2f, 0.2f}, {1, 0, 0})};
  w[0].local = camera_at({5, 0, 0}, {10, 0, 0});  // looks away from the volume
  const LayoutResult r = layout_destinations(default_camera(), kCube, w);
  EXPECT_EQ(r.widgets[0].placement, Placement::Unplaced);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0], "widget 0 (unwrap): its volume is not in front of its local camera; not laid out");
  EXPECT_EQ(r.steps, 0);
}

TEST(WidgetLayout, ChildPlacedBesideItsParentsDestinationWithoutMovingTheDefaultCamera) {
  std::vector<LayoutWidget> w = {unwrap_widget({0.6f, -0.5f, -0.5f}, {1.4f, 0.5f, 0.5f}, {1, 0, 0})};
  const LayoutResult parent_only = layout_destinations(default_camera(), kCube, w);
  // The child's default camera is the parent's local camera: its own local camera is built from it.
  LayoutWidget child = unwrap_widget({0.9f, 0.2f, -0.1f}, {1.1f, 0.4f, 0.1f}, {1, 0, 1}, 5.0f);
  child.parent = 0;
  w.push_back(child);
  const LayoutResult r = layout_destinations(default_camera(), kCube, w);
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(std::memcmp(&r.default_camera, &parent_only.default_camera, sizeof(PvCamera)), 0);
  EXPECT_EQ(std::memcmp(&r.widgets[0].local, &parent_only.widgets[0].local, sizeof(PvCamera)), 0);
  EXPECT_EQ(r.widgets[1].placement, Placement::Child);
  const ScreenBox parent_box = screen_box(r.widgets[0].local, w[0].volume_points);
  const ScreenBox child_box = screen_box(r.widgets[1].local, w[1].volume_points);
  const ScreenBox pm = screen_box(r.default_camera, kCube);
  EXPECT_TRUE(on_screen(child_box));
  EXPECT_TRUE(disjoint(child_box, parent_box));
  EXPECT_TRUE(disjoint(child_box, pm));
  // Beside the parent's box: adjacent with the margin on one side.
  const float m = LayoutOptions{}.margin;
  const bool beside = std::abs(child_box.min.x - parent_box.max.x - m) < kEps ||
                      std::abs(parent_box.min.x - child_box.max.x - m) < kEps ||
                      std::abs(child_box.min.y - parent_box.max.y - m) < kEps ||
                      std::abs(parent_box.min.y - child_box.max.y - m) < kEps;
  EXPECT_TRUE(beside);
}

TEST(WidgetLayout, ChildFisheyeStaysOnItsParentsCutOut) {
  // Fig. 19: a fish-eye on the contact point inside a clipping section.
  std::vector<LayoutWidget> w = {clip_widget({-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f})};
  LayoutWidget fish;
  fish.kind = WidgetKind::Fisheye;
  fish.parent = 0;
  fish.volume_points = box_corners({0.1f, 0.1f, 0.1f}, {0.3f, 0.3f, 0.3f});
  fish.local = camera_at({0, 0, 6}, {0, 0, 0});  // dollied from the clip camera (as given)
  w.push_back(fish);
  const LayoutResult r = layout_destinations(default_camera(), kCube, w);
  const glm::vec3 c = mean(fish.volume_points);
  const glm::vec3 at_parent = project_point(r.widgets[0].local, c), at_fish = project_point(r.widgets[1].local, c);
  EXPECT_GT(at_parent.x, 0.25f);  // the clip's cut-out is beside the model
  EXPECT_NEAR(at_fish.x, at_parent.x, kEps);
  EXPECT_NEAR(at_fish.y, at_parent.y, kEps);
}

std::vector<LayoutWidget> eight_widgets() {
  std::vector<LayoutWidget> w;
  for (int i = 0; i < 3; ++i) w.push_back(clip_widget({-1.5f, 1.0f - 2.0f * i, -1}, {1.5f, 3.0f - 2.0f * i, 1}));
  for (LayoutWidget& u : chain_of_three(0.0f)) {
    if (u.chain >= 0) u.chain += 3;
    w.push_back(u);
  }
  LayoutWidget child = unwrap_widget({-0.1f, -0.1f, 0.9f}, {0.1f, 0.1f, 1.1f}, {0, 1, 1}, 4.0f);
  child.parent = 3;
  w.push_back(child);
  LayoutWidget fish;
  fish.kind = WidgetKind::Fisheye;
  fish.volume_points = box_corners({1.8f, 1.8f, 0.8f}, {2.2f, 2.2f, 1.2f});
  fish.local = camera_at({0, 0, 6}, {0, 0, 0});
  w.push_back(fish);
  return w;
}
const std::vector<glm::vec3> kTallModel = box_corners({-3, -3, -1}, {3, 3, 1});

TEST(WidgetLayout, EightWidgetsTogether) {
  const std::vector<LayoutWidget> w = eight_widgets();
  const LayoutResult r = layout_destinations(default_camera(), kTallModel, w);
  EXPECT_TRUE(r.warnings.empty());
  for (size_t k = 0; k < 6; ++k) expect_placed_clear(r, kTallModel, w, k);
  EXPECT_TRUE(r.widgets[6].fits);
  for (size_t k = 0; k < 7; ++k)
    for (size_t q = 0; q < k; ++q) EXPECT_TRUE(disjoint(r.widgets[k].box, r.widgets[q].box)) << k << " " << q;
}

TEST(WidgetLayout, Deterministic) {
  const std::vector<LayoutWidget> w = eight_widgets();
  const LayoutResult a = layout_destinations(default_camera(), kTallModel, w);
  const LayoutResult b = layout_destinations(default_camera(), kTallModel, w);
  EXPECT_GT(a.steps, 0);
  EXPECT_EQ(layout_report(a), layout_report(b));
  EXPECT_EQ(std::memcmp(&a.default_camera, &b.default_camera, sizeof(PvCamera)), 0);
  ASSERT_EQ(a.widgets.size(), b.widgets.size());
  for (size_t k = 0; k < a.widgets.size(); ++k)
    EXPECT_EQ(std::memcmp(&a.widgets[k].local, &b.widgets[k].local, sizeof(PvCamera)), 0) << k;
  for (size_t k = 0; k < 6; ++k) expect_placed_clear(a, kTallModel, w, k);
}

TEST(WidgetLayout, VolumeLargerThanTheScreenWarnsAndLeavesTheDefaultCameraAlone) {
  std::vector<LayoutWidget> w = {unwrap_widget({-4, -4, 0.9f}, {4, 4, 1.1f}, {0, 0, 1}, 3.0f),
                                 unwrap_widget({0.8f, -0.2f, -0.2f}, {1.2f, 0.2f, 0.2f}, {1, 0, 0})};
  const LayoutResult r = layout_destinations(default_camera(), kCube, w);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("widget 0 (unwrap): its volume's box"), std::string::npos) << r.warnings[0];
  EXPECT_FALSE(r.widgets[0].fits);
  EXPECT_EQ(r.steps, 0);
  expect_placed_clear(r, kCube, w, 1);  // the other widget is still laid out
}

TEST(WidgetLayout, NoPlacementFitsEndsWithAWarningWithinTheStepBound) {
  // Two unwrap widgets about 1.0 wide at the same height: with a gap to p_m on each side, their
  // boxes can never both fit in the 1.96 usable width, whatever the default camera does.
  const std::vector<LayoutWidget> w = {unwrap_widget({-1, -0.2f, 0.9f}, {1, 0.2f, 1.1f}, {0, 0, 1}, 3.6f),
                                       unwrap_widget({-1, -0.2f, -1.1f}, {1, 0.2f, -0.9f}, {0, 0, -1}, 3.6f)};
  for (const LayoutWidget& u : w)
    ASSERT_GT(screen_box(u.local, u.volume_points).max.x - screen_box(u.local, u.volume_points).min.x, 0.99f);
  const LayoutResult r = layout_destinations(default_camera(), kCube, w);
  EXPECT_EQ(r.steps, LayoutOptions{}.max_steps);
  ASSERT_FALSE(r.warnings.empty());
  bool named = false;
  for (const std::string& s : r.warnings)
    named |= s.find("no placement fits on screen and clear of the model after 64 steps") != std::string::npos;
  EXPECT_TRUE(named) << r.warnings[0];
  EXPECT_TRUE(!r.widgets[0].fits || !r.widgets[1].fits);
}

TEST(WidgetLayout, BadRelationsThrowWithThePointer) {
  std::vector<LayoutWidget> w(2, unwrap_widget({0.8f, -0.2f, -0.2f}, {1.2f, 0.2f, 0.2f}, {1, 0, 0}));
  auto pointer_of = [&](const std::vector<LayoutWidget>& ws) {
    try {
      layout_destinations(default_camera(), kCube, ws);
    } catch (const InputError& e) {
      return e.where();
    }
    return std::string("no error");
  };
  std::vector<LayoutWidget> bad = w;
  bad[1].parent = 5;
  EXPECT_EQ(pointer_of(bad), "/widgets/1/parent");
  bad = w;
  bad[0].parent = 1, bad[1].parent = 0;
  EXPECT_EQ(pointer_of(bad), "/widgets/0/parent");
  bad = w;
  bad[0].chain = 1, bad[1].chain = 0;
  EXPECT_EQ(pointer_of(bad), "/widgets/0/chain");
  bad = w;
  bad[1].chain = 0, bad[1].parent = 0;  // a chain across parents (1's parent is 0, 0's is none)
  EXPECT_EQ(pointer_of(bad), "/widgets/1/chain");
  bad = w;
  bad[0].fixed_scale = 0.0f;
  EXPECT_EQ(pointer_of(bad), "/widgets/0/fixed_scale");
}

TEST(WidgetLayout, ReportIsJsonWithTheCamerasBoxesAndWarnings) {
  const std::vector<LayoutWidget> w = eight_widgets();
  const LayoutResult r = layout_destinations(default_camera(), kTallModel, w);
  const nlohmann::json j = nlohmann::json::parse(layout_report(r));
  EXPECT_FLOAT_EQ(j["default_camera"]["zoom"].get<float>(), r.default_camera.lens.x);
  EXPECT_FLOAT_EQ(j["default_camera"]["cop"][0].get<float>(), r.default_camera.cop.x);
  EXPECT_EQ(j["steps"].get<int>(), r.steps);
  ASSERT_EQ(j["widgets"].size(), w.size());
  EXPECT_EQ(j["widgets"][0]["kind"], "clip");
  EXPECT_EQ(j["widgets"][4]["placement"], "chained");
  EXPECT_EQ(j["widgets"][7]["placement"], "in_place");
  EXPECT_FLOAT_EQ(j["widgets"][3]["box"]["min"][0].get<float>(), r.widgets[3].box.min.x);
  EXPECT_EQ(j["warnings"].size(), r.warnings.size());
}

// Issue 4: destination computation <= 10 ms per frame; 8 widgets with pan/zoom steps.
TEST(WidgetLayout, EightWidgetsFarBelowTenMilliseconds) {
  const std::vector<LayoutWidget> w = eight_widgets();
  const PvCamera d = default_camera();
  constexpr int kCalls = 2000;
  int steps = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < kCalls; ++i) steps += layout_destinations(d, kTallModel, w).steps;
  const double per_call = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / kCalls;
  std::printf("layout_destinations, 8 widgets, %d pan/zoom steps: %.1f us per call\n", steps / kCalls, per_call * 1e6);
  RecordProperty("microseconds_per_call", std::to_string(per_call * 1e6));
  EXPECT_GT(steps, 0);
  EXPECT_LT(per_call, 1e-3);  // a tenth of the budget, even in a debug build
}

}  // namespace
}  // namespace pv
