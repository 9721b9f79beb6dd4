// Morph sequences' direction paths: waypoints parsed with located errors,
// frames evenly spaced by arc length along great circles, the waypoints
// themselves hit exactly.
#include <cmath>

#include <gtest/gtest.h>

#include "core/error.h"
#include "ibr/direction_path.h"

namespace {

double angle_between(const pv::PanTilt& a, const pv::PanTilt& b) {
  return glm::degrees(
      std::acos(std::clamp(glm::dot(pv::pan_tilt_direction(a.pan, a.tilt), pv::pan_tilt_direction(b.pan, b.tilt)), -1.0, 1.0)));
}

TEST(IbrDirectionPath, ParsesWaypoints) {
  const auto w = pv::parse_direction_path("10:20,-30.5:45", "--path");
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[1].pan, -30.5);
  EXPECT_EQ(w[1].tilt, 45.0);
  for (const char* bad : {"", "10", "10:x", "10:20,", "10:20:30", "10:95"}) {
    try {
      pv::parse_direction_path(bad, "--path");
      ADD_FAILURE() << "accepted \"" << bad << "\"";
    } catch (const pv::InputError& e) {
      EXPECT_EQ(e.file(), "--path");
      EXPECT_NE(e.where().find("waypoint"), std::string::npos) << e.what();
    }
  }
}

TEST(IbrDirectionPath, EvenArcLengthThroughTheWaypoints) {
  // Two arcs of 90 and 30 degrees along the equator and up a meridian: 13
  // frames, 10 degrees apart.
  const std::vector<pv::PanTilt> w{{0, 0}, {90, 0}, {90, 30}};
  const auto d = pv::sample_direction_path(w, 13, "--path");
  ASSERT_EQ(d.size(), 13u);
  for (size_t i = 1; i < d.size(); ++i) EXPECT_NEAR(angle_between(d[i - 1], d[i]), 10.0, 1e-9) << i;
  EXPECT_EQ(d[0].pan, 0.0);
  EXPECT_NEAR(d[9].pan, 90.0, 1e-9);
  EXPECT_NEAR(d[9].tilt, 0.0, 1e-9);
  EXPECT_EQ(d[12].pan, 90.0);
  EXPECT_EQ(d[12].tilt, 30.0);
  EXPECT_EQ(pv::sample_direction_path(w, 1, "--path").size(), 1u);
}

TEST(IbrDirectionPath, RejectsOppositeWaypointsAndNoFrames) {
  EXPECT_THROW(pv::sample_direction_path({{0, 0}, {180, 0}}, 5, "--path"), pv::InputError);
  EXPECT_THROW(pv::sample_direction_path({{0, 0}, {10, 0}}, 0, "--path"), pv::InputError);
}

}  // namespace
