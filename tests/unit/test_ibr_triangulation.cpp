// The spherical triangulation of object movie views: it covers the captured range with no gaps
// or overlaps, nothing outside it, and its barycentric weights sum to 1 and reach 1 at the views.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.h"
#include "ibr/capture_plan.h"
#include "ibr/view_triangulation.h"

namespace {

struct Grid {
  const char* name;
  pv::AngleSteps pan, tilt;
  double jitter;
};

// Full sphere with poles; partial ranges under and over a hemisphere; a full ring of pans with
// open caps; a hole in pan with a pole; jittered grids.
const Grid kGrids[] = {
    {"sphere", {0, 330, 30}, {-90, 90, 30}, 0},          {"quarter", {0, 90, 30}, {0, 60, 30}, 0},
    {"ring_open_caps", {0, 330, 30}, {-30, 60, 30}, 0},  {"wedge_hole_pole", {0, 270, 45}, {-60, 90, 30}, 0},
    {"over_half", {-120, 120, 30}, {-60, 60, 30}, 0},    {"upper_band", {10, 100, 15}, {30, 75, 15}, 0},
    {"quarter_jittered", {0, 90, 30}, {0, 60, 30}, 3},   {"ring_jittered", {0, 330, 30}, {-30, 60, 30}, 3},
    {"sphere_jittered", {0, 345, 15}, {-90, 90, 15}, 2},
};

// Inside the spherical triangle (a, b, c counter-clockwise from outside), by triple products:
// independent of find_triangle's plane-hit barycentrics.
bool in_spherical_triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  return glm::dot(glm::cross(a, b), d) >= 0 && glm::dot(glm::cross(b, c), d) >= 0 && glm::dot(glm::cross(c, a), d) >= 0;
}

int containing_triangles(const pv::ViewTriangulation& t, const glm::dvec3& d) {
  int count = 0;
  for (const pv::ViewTriangle& tri : t.triangles)
    count +=
        in_spherical_triangle(t.directions[tri.views[0]], t.directions[tri.views[1]], t.directions[tri.views[2]], d);
  return count;
}

// Van Oosterom and Strackee's solid angle of a spherical triangle.
double solid_angle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  return 2.0 *
         std::atan2(std::abs(glm::dot(a, glm::cross(b, c))), 1.0 + glm::dot(a, b) + glm::dot(b, c) + glm::dot(c, a));
}

glm::dvec3 random_direction(std::mt19937& g) {
  std::normal_distribution<double> n(0.0, 1.0);
  return glm::normalize(glm::dvec3(n(g), n(g), n(g)));
}

// The grid's nominal range shrunk (inside = true) or widened by `margin` degrees.
bool in_nominal_range(const Grid& grid, const glm::dvec3& d, double margin, bool inside) {
  const pv::PanTilt a = pv::pan_tilt_of(d);
  const double m = inside ? margin : -margin;
  if (a.tilt < grid.tilt.first + m || a.tilt > grid.tilt.last - m) return false;
  const bool full_pan = grid.pan.last - grid.pan.first + grid.pan.step >= 360.0 - 1e-9;
  if (full_pan || std::abs(a.tilt) > 90.0 - 1e-9) return true;
  const double span = grid.pan.last - grid.pan.first - 2.0 * m;
  double past = std::fmod(a.pan - (grid.pan.first + m), 360.0);  // degrees past the (moved) first pan
  if (past < 0.0) past += 360.0;
  return past <= span;
}

class Triangulation : public ::testing::TestWithParam<Grid> {};

TEST_P(Triangulation, CoversTheRangeOnceAndNothingElse) {
  const Grid& grid = GetParam();
  const auto directions = pv::plan_directions(grid.pan, grid.tilt, grid.jitter, 11);
  const pv::ViewTriangulation t = pv::triangulate_directions(directions, "om/manifest.json");
  ASSERT_FALSE(t.triangles.empty());
  // The margin: the jitter, plus the sag of a great-circle arc between two neighbours of a
  // boundary row of constant tilt t from its latitude circle, atan(tan t / cos(step / 2)) - t,
  // plus a hair.
  double sag = 0.0;
  for (double row : {grid.tilt.first, grid.tilt.last})
    if (std::abs(row) < 89.0)
      sag = std::max(sag, glm::degrees(std::atan(std::tan(glm::radians(std::abs(row))) /
                                                 std::cos(glm::radians(grid.pan.step / 2)))) -
                              std::abs(row));
  const double margin = grid.jitter + sag + 0.2;
  std::mt19937 g(5);
  int inside = 0, outside = 0;
  for (int i = 0; i < 20000; ++i) {
    const glm::dvec3 d = random_direction(g);
    const int count = containing_triangles(t, d);
    ASSERT_LE(count, 1) << "overlap at pan " << pv::pan_tilt_of(d).pan << " tilt " << pv::pan_tilt_of(d).tilt;
    const auto hit = pv::find_triangle(t, d);
    EXPECT_EQ(hit.has_value(), count == 1);
    if (in_nominal_range(grid, d, margin, true)) {
      ++inside;
      EXPECT_EQ(count, 1) << "gap at pan " << pv::pan_tilt_of(d).pan << " tilt " << pv::pan_tilt_of(d).tilt;
    } else if (!in_nominal_range(grid, d, margin, false)) {
      ++outside;
      EXPECT_EQ(count, 0) << "covered outside at pan " << pv::pan_tilt_of(d).pan << " tilt " << pv::pan_tilt_of(d).tilt;
    }
  }
  EXPECT_GT(inside, 500);
  if (std::string(grid.name).find("sphere") != std::string::npos) {
    EXPECT_EQ(outside, 0);
    double total = 0.0;  // the triangles' solid angles add up to the whole sphere: no gap, no overlap
    for (const pv::ViewTriangle& tri : t.triangles)
      total += solid_angle(t.directions[tri.views[0]], t.directions[tri.views[1]], t.directions[tri.views[2]]);
    EXPECT_NEAR(total, 4.0 * M_PI, 1e-9);
  } else {
    EXPECT_GT(outside, 500);
  }
}

TEST_P(Triangulation, WeightsSumToOneAndReachOneAtEveryView) {
  const Grid& grid = GetParam();
  const auto directions = pv::plan_directions(grid.pan, grid.tilt, grid.jitter, 11);
  const pv::ViewTriangulation t = pv::triangulate_directions(directions, "om/manifest.json");
  for (size_t v = 0; v < directions.size(); ++v) {
    SCOPED_TRACE(v);
    const pv::TriangleHit hit = pv::locate_direction(t, directions[v].pan, directions[v].tilt);
    const pv::ViewTriangle& tri = t.triangles[hit.triangle];
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(hit.weights[k], tri.views[k] == static_cast<int>(v) ? 1.0 : 0.0, 1e-9);
  }
  std::mt19937 g(9);
  for (int i = 0; i < 2000; ++i) {
    if (auto hit = pv::find_triangle(t, random_direction(g))) {
      EXPECT_NEAR(hit->weights[0] + hit->weights[1] + hit->weights[2], 1.0, 1e-12);
      for (double w : hit->weights) EXPECT_TRUE(w >= 0.0 && w <= 1.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Grids, Triangulation, ::testing::ValuesIn(kGrids),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(TriangulationErrors, OutsideTheRangeStatesIt) {
  const auto directions = pv::plan_directions({0, 90, 30}, {0, 60, 30}, 0, 0);
  const pv::ViewTriangulation t = pv::triangulate_directions(directions, "om/manifest.json");
  try {
    pv::locate_direction(t, 180, 10);
    ADD_FAILURE() << "no error";
  } catch (const pv::InputError& e) {
    EXPECT_EQ(e.file(), "om/manifest.json");
    EXPECT_NE(
        e.message().find("pan 180, tilt 10 is outside the captured range (pan 0..90 (pan increasing), tilt 0..60"),
        std::string::npos)
        << e.what();
  }
  EXPECT_THROW(pv::locate_direction(t, 45, 75), pv::InputError);  // above the top row
  EXPECT_THROW(pv::locate_direction(t, -10, 30), pv::InputError);
  EXPECT_NO_THROW(pv::locate_direction(t, 45, 30));
}

TEST(TriangulationErrors, DegenerateViewSetsAreInputErrors) {
  // A single-tilt object movie (all on the equator, or on one latitude circle), and two views.
  EXPECT_THROW(pv::triangulate_directions(pv::plan_directions({0, 330, 30}, {0, 0, 0}, 0, 0), "m"), pv::InputError);
  EXPECT_THROW(pv::triangulate_directions(pv::plan_directions({0, 330, 30}, {20, 20, 0}, 0, 0), "m"), pv::InputError);
  EXPECT_THROW(pv::triangulate_directions({{0, 0}, {30, 0}}, "m"), pv::InputError);
}

}  // namespace
