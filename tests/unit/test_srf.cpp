// The shadow reference frame from four clicks: synthetic cuboids (seeded random rotations,
// positions and views) projected to sub-pixel clicks give back their rotation within 0.1 degree,
// both Necker solutions, and the right-handed default; degenerate clicks are InputErrors that say why.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "input_error.h"
#include "pano/srf.h"

namespace pv {
namespace {

struct Cuboid {
  glm::dvec3 origin{0.0};
  glm::dmat3 axes{1.0};  // columns: unit edge directions (a rotation, or a reflection for left-handed labels)
  glm::dvec3 lengths{1.0};
  glm::dvec3 end(int k) const { return origin + lengths[k] * axes[k]; }
};

glm::dmat3 random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  glm::dvec4 q(n(rng), n(rng), n(rng), n(rng));
  q = glm::normalize(q);
  const double w = q.x, x = q.y, y = q.z, z = q.w;
  // Columns of the rotation matrix of unit quaternion (w, x, y, z).
  return glm::dmat3(glm::dvec3(1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w)),
                    glm::dvec3(2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w)),
                    glm::dvec3(2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)));
}

double rotation_angle_degrees(const glm::dmat3& a, const glm::dmat3& b) {
  const glm::dmat3 d = glm::transpose(a) * b;
  const double c = std::clamp((d[0][0] + d[1][1] + d[2][2] - 1.0) / 2.0, -1.0, 1.0);
  return glm::degrees(std::acos(c));
}

// A random view and a cuboid whose four vertices it sees well apart (so the clicks are not
// degenerate); false when this draw fails that.
bool draw_trial(std::mt19937& rng, DewarpedView& view, Cuboid& cuboid, SrfClicks& clicks) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  view.pan = -180.0 + 360.0 * u(rng);
  view.tilt = -70.0 + 140.0 * u(rng);
  view.fov_y = 30.0 + 60.0 * u(rng);
  view.width = 640;
  view.height = 480;
  const PinholeCamera camera = view_camera(view);
  const glm::dvec2 at(80 + 480 * u(rng), 60 + 360 * u(rng));
  const double distance = 1.0 + 20.0 * u(rng);  // any scale: the SRF fixes |O| = 1000 itself
  cuboid.origin = distance * ray_of_pixel(camera, at);
  cuboid.axes = random_rotation(rng);
  for (int k = 0; k < 3; ++k) cuboid.lengths[k] = distance * (0.05 + 0.3 * u(rng));
  glm::dvec2 p[4];
  for (int k = 0; k < 4; ++k) {
    const auto pixel = pixel_of_direction(camera, k == 0 ? cuboid.origin : cuboid.end(k - 1));
    if (!pixel || pixel->x < 0 || pixel->y < 0 || pixel->x > view.width - 1 || pixel->y > view.height - 1) return false;
    p[k] = *pixel;
  }
  for (int i = 1; i < 4; ++i)
    if (glm::length(p[i] - p[0]) < 25.0) return false;  // edges of a few pixels are not clicked
  clicks = SrfClicks{p[0], p[1], p[2], p[3]};
  return true;
}

TEST(Srf, SyntheticCuboidsGiveBackTheirRotation) {
  std::mt19937 rng(20261214);
  int trials = 0, both = 0, attempts = 0, degenerate = 0;
  double worst = 0.0, worst_orthogonality = 0.0;
  while (trials < 300 && attempts < 100000) {
    ++attempts;
    DewarpedView view;
    Cuboid truth;
    SrfClicks clicks;
    if (!draw_trial(rng, view, truth, clicks)) continue;
    SrfResult r;
    try {
      r = solve_srf(view_camera(view), clicks, "--points");
    } catch (const InputError& e) {
      // Only a face seen edge-on (within a pixel) may refuse a real cuboid.
      EXPECT_NE(std::string(e.what()).find("collinear"), std::string::npos) << e.what();
      ++degenerate;
      continue;
    }
    ++trials;
    ASSERT_FALSE(r.solutions.empty());
    ASSERT_EQ(r.default_solution, 0);
    const SrfSolution& chosen = r.solutions[0];
    EXPECT_TRUE(chosen.right_handed) << "trial " << trials;
    // The default is the truth (right-handed labels): its rotation, origin direction and edge ratios.
    const double error = rotation_angle_degrees(chosen.rotation, truth.axes);
    worst = std::max(worst, error);
    EXPECT_LT(error, 0.1) << "trial " << trials << " view pan " << view.pan << " tilt " << view.tilt;
    EXPECT_NEAR(glm::length(chosen.origin), kSrfOriginDistance, 1e-9);
    const double scale = kSrfOriginDistance / glm::length(truth.origin);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(chosen.edge_lengths[k], truth.lengths[k] * scale, 1e-6 * kSrfOriginDistance);
    if (r.solutions.size() == 2) {
      ++both;
      EXPECT_FALSE(r.solutions[1].right_handed) << "the Necker pair has opposite handedness";
      EXPECT_GT(rotation_angle_degrees(r.solutions[1].rotation, truth.axes), 1.0);
    } else {
      ASSERT_EQ(r.rejected.size(), 1u) << "a root dropped says why";
      EXPECT_NE(r.rejected[0].find("behind the panorama center"), std::string::npos) << r.rejected[0];
    }
    for (const SrfSolution& s : r.solutions)
      worst_orthogonality = std::max(worst_orthogonality, s.orthogonality_error_degrees);
  }
  EXPECT_EQ(trials, 300);
  EXPECT_LT(degenerate, trials / 20);
  // The mirror root of a cuboid in front is almost always in front too.
  EXPECT_GT(both, trials * 9 / 10) << both << " of " << trials;
  EXPECT_LT(worst_orthogonality, 1e-6);
  std::printf(
      "srf: %d trials (%d degenerate draws skipped), both Necker solutions in %d; worst rotation error %.3g deg\n",
      trials, degenerate, both, worst);
}

TEST(Srf, LeftHandedLabelsAreTheSecondSolution) {
  // Clicks of a cuboid with X and Y swapped: the labelled frame is left-handed, so the truth is
  // the left-handed solution and the default (right-handed) is its Necker twin.
  std::mt19937 rng(7);
  int checked = 0;
  for (int attempt = 0; attempt < 10000 && checked < 50; ++attempt) {
    DewarpedView view;
    Cuboid truth;
    SrfClicks clicks;
    if (!draw_trial(rng, view, truth, clicks)) continue;
    std::swap(clicks.x, clicks.y);
    SrfResult r;
    try {
      r = solve_srf(view_camera(view), clicks, "--points");
    } catch (const InputError&) {
      continue;
    }
    if (r.solutions.size() != 2) continue;
    ++checked;
    EXPECT_TRUE(r.solutions[0].right_handed);
    const SrfSolution& left = r.solutions[1];
    ASSERT_FALSE(left.right_handed);
    // Its rotation has x = O->X (the truth's y), y = O->Y (the truth's x), z = -(O->Z).
    const glm::dmat3 expected(truth.axes[1], truth.axes[0], -truth.axes[2]);
    EXPECT_LT(rotation_angle_degrees(left.rotation, expected), 0.1);
  }
  EXPECT_EQ(checked, 50);
}

TEST(Srf, TheRotationIsProper) {
  DewarpedView view;
  const SrfResult r =
      solve_srf(view_camera(view), SrfClicks{{320, 300}, {480, 340}, {170, 350}, {325, 120}}, "--points");
  for (const SrfSolution& s : r.solutions) {
    EXPECT_NEAR(glm::determinant(s.rotation), 1.0, 1e-9);
    const glm::dmat3 i = glm::transpose(s.rotation) * s.rotation;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) EXPECT_NEAR(i[a][b], a == b ? 1.0 : 0.0, 1e-9);
  }
}

// Degenerate clicks in a 640x480, 60-degree view (the rays' geometry does not depend on pan and tilt).
std::string degenerate(const SrfClicks& k) {
  DewarpedView view;
  view.pan = 25;
  view.tilt = -15;
  return pv_test::input_error([&] { solve_srf(view_camera(view), k, "--points"); });
}

TEST(Srf, RepeatedPointsAreBadInput) {
  const std::string m = degenerate({{320, 240}, {320.4, 240.2}, {200, 300}, {330, 100}});
  EXPECT_NE(m.find("--points: OX: repeated point: O (320, 240) and X (320.4, 240.2) are less than a pixel apart"),
            std::string::npos)
      << m;
}

TEST(Srf, CollinearPointsAreBadInput) {
  const std::string m = degenerate({{320, 240}, {420, 240}, {520, 240.3}, {330, 100}});
  EXPECT_NE(m.find("--points: OXY: collinear points: O, X and Y lie on one line"), std::string::npos) << m;
  EXPECT_NE(m.find("edge-on"), std::string::npos) << m;
  const std::string z = degenerate({{320, 240}, {420, 250}, {200, 300}, {140, 330.4}});
  EXPECT_NE(z.find("O, Y and Z lie on one line"), std::string::npos) << z;
}

TEST(Srf, RaysThatCannotMeetTheConstraintsAreBadInput) {
  // Three edges inside a 30-degree wedge: no perpendicular trihedron projects like that.
  const std::string none = degenerate({{320, 240}, {420, 250}, {410, 200}, {400, 160}});
  EXPECT_NE(none.find("no cuboid fits these clicks"), std::string::npos) << none;
  EXPECT_NE(none.find("no real root"), std::string::npos) << none;
  EXPECT_NE(none.find("image angles at O"), std::string::npos) << none;
  // Real roots, but each puts an edge end behind the panorama center.
  const std::string behind = degenerate({{611, 367}, {145, 443}, {40, 173}, {617, 266}});
  EXPECT_NE(behind.find("no cuboid fits these clicks"), std::string::npos) << behind;
  EXPECT_NE(behind.find("puts X behind the panorama center"), std::string::npos) << behind;
  EXPECT_NE(behind.find("puts Y behind the panorama center"), std::string::npos) << behind;
}

TEST(Srf, PointsOutsideTheViewAreBadInput) {
  const std::string m = degenerate({{320, 240}, {700, 250}, {200, 300}, {330, 100}});
  EXPECT_NE(m.find("--points: X: X (700, 250) is outside the 640x480 view"), std::string::npos) << m;
}

}  // namespace
}  // namespace pv
