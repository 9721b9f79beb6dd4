// Rectification (eq. 3): after H_i the three views share R_r, and points of a synthetic scene
// move between the rectified views only along the predicted baselines, by f R_r (C_i - C_j)_xy / Z.
#include <gtest/gtest.h>

#include <random>

#include "ibr/capture_plan.h"
#include "ibr/rectification.h"
#include "ibr/view_geometry.h"

namespace {

pv::ObjectMovie synthetic_om(double jitter) {
  pv::ObjectMovie om;
  om.manifest = "synthetic/manifest.json";
  om.radius = 5.0;
  for (const pv::PanTilt& d : pv::plan_directions({0, 330, 30}, {-60, 90, 30}, jitter, 3))
    om.views.push_back({"", d.pan, d.tilt, {800.0, 800.0, 319.5, 239.5, 640, 480}});
  return om;
}

glm::dvec2 apply(const glm::dmat3& H, const glm::dvec2& p) {
  const glm::dvec3 q = H * glm::dvec3(p, 1.0);
  return {q.x / q.z, q.y / q.z};
}

double max_abs(const glm::dmat3& m) {
  double out = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) out = std::max(out, std::abs(m[c][r]));
  return out;
}

class Rectification : public ::testing::TestWithParam<double> {};

TEST_P(Rectification, ViewsShareTheOrientationOfTheTrianglesNormal) {
  const pv::ObjectMovie om = synthetic_om(GetParam());
  const pv::ViewTriangulation t = pv::triangulate_views(om);
  ASSERT_GT(t.triangles.size(), 20u);
  for (const pv::ViewTriangle& tri : t.triangles) {
    const pv::Rectification r = pv::rectify_triangle(om, tri);
    const glm::dmat3& Rr = r.rotation;
    EXPECT_LT(max_abs(Rr * glm::transpose(Rr) - glm::dmat3(1.0)), 1e-12);
    EXPECT_NEAR(glm::determinant(Rr), 1.0, 1e-12);
    const glm::dvec3 x = glm::transpose(Rr)[0], z = glm::transpose(Rr)[2];  // rows of R_r
    const glm::dvec3 normal = glm::normalize(glm::cross(r.centers[1] - r.centers[0], r.centers[2] - r.centers[0]));
    EXPECT_NEAR(std::abs(glm::dot(z, normal)), 1.0, 1e-12);  // viewing axis along the triangle's normal
    EXPECT_LT(glm::dot(z, r.centers[0]), 0.0);               // ... towards the object
    EXPECT_NEAR(glm::dot(x, glm::normalize(r.centers[1] - r.centers[0])), 1.0, 1e-12);  // x along C1 -> C2
    for (int k = 0; k < 3; ++k) {
      const pv::OmView& v = om.views[r.views[k]];
      // The rectified camera's rotation, K_r^-1 H_i K_i R_i, is R_r for all three views.
      const glm::dmat3 turned = glm::inverse(r.K) * r.homographies[k] * pv::intrinsic_matrix(v.intrinsics) *
                                pv::camera_rotation(v.pan, v.tilt);
      EXPECT_LT(max_abs(turned - Rr), 1e-12);
    }
  }
}

TEST_P(Rectification, PointsMoveOnlyAlongThePredictedBaselines) {
  const pv::ObjectMovie om = synthetic_om(GetParam());
  const pv::ViewTriangulation t = pv::triangulate_views(om);
  std::mt19937 g(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (const pv::ViewTriangle& tri : t.triangles) {
    const pv::Rectification r = pv::rectify_triangle(om, tri);
    const double f = r.K[0][0];
    for (int n = 0; n < 50; ++n) {
      const glm::dvec3 P(u(g), u(g), u(g));  // inside the object's cube, well in front of every camera
      std::array<glm::dvec2, 3> rectified;
      for (int k = 0; k < 3; ++k) {
        const pv::OmView& v = om.views[r.views[k]];
        // Project with the original camera, then apply H_i.
        const glm::dvec2 p = pv::project_to_pixels(pv::intrinsic_matrix(v.intrinsics),
                                                   pv::camera_rotation(v.pan, v.tilt), pv::camera_center(om, v), P);
        rectified[k] = apply(r.homographies[k], p);
        EXPECT_LT(glm::length(rectified[k] - pv::rectified_pixel(r, k, P)), 1e-6);
      }
      const double Z = r.depth(P);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          if (i == j) continue;
          const glm::dvec3 baseline = r.rotation * (r.centers[i] - r.centers[j]);
          const glm::dvec2 predicted = f * glm::dvec2(baseline) / Z;
          worst = std::max(worst, glm::length(rectified[j] - rectified[i] - predicted));
        }
    }
  }
  EXPECT_LT(worst, 1e-3) << "pixels";
}

INSTANTIATE_TEST_SUITE_P(Jitter, Rectification, ::testing::Values(0.0, 4.0));

TEST(RectificationWarp, WarpsByTheHomographyWithPixelCentersAtIntegers) {
  // An image whose colour is its pixel's coordinates: bilinear interpolation of a linear
  // function is exact, so every warped pixel must hold the coordinates H^-1 maps it to.
  pv::Image image;
  image.width = 64;
  image.height = 48;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) image.rgba.insert(image.rgba.end(), {x / 64.0f, y / 48.0f, 0.25f, 1.0f});
  glm::dmat3 H(1.0);
  H[0][0] = 1.02, H[1][0] = 0.03, H[2][0] = -1.5;  // column-major: H[col][row]
  H[0][1] = -0.02, H[1][1] = 0.98, H[2][1] = 2.25;
  H[0][2] = 1e-4, H[1][2] = -2e-4;
  const pv::Image out = pv::warp_image(image, H, 64, 48);
  const glm::dmat3 inverse = glm::inverse(H);
  int checked = 0;
  for (int y = 5; y < 43; ++y)
    for (int x = 5; x < 59; ++x) {
      const glm::dvec2 source = apply(inverse, {x, y});
      if (source.x < 1 || source.y < 1 || source.x > 62 || source.y > 46) continue;
      const float* px = &out.rgba[(static_cast<size_t>(y) * 64 + x) * 4];
      // OpenCV's bilinear warps place samples to 1/32 pixel (INTER_BITS = 5).
      EXPECT_NEAR(px[0] * 64.0, source.x, 1.0 / 60.0);
      EXPECT_NEAR(px[1] * 48.0, source.y, 1.0 / 60.0);
      EXPECT_NEAR(px[3], 1.0, 1e-6);
      ++checked;
    }
  EXPECT_GT(checked, 1500);
  // Outside the source: transparent.
  EXPECT_EQ(out.rgba[3], 0.0f);  // pixel (0, 0) comes from y < -2
}

}  // namespace
