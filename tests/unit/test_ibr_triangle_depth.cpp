// Three-view depth of a rectified triangle: a textured plane parallel to the
// centers' plane at a known depth Z, seen by three rectified cameras, must give
// s = 1/Z, i.e. every pair's disparity f*|baseline|/Z, within half a pixel.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "ibr/triangle_depth.h"

namespace {

constexpr int kW = 320, kH = 240;
constexpr double kF = 400.0, kDepth = 5.0,
                 kHalf = 1.2;  // the plane's half side, ORF units

// Rectified cameras at z = -Z looking along +z (R_r = identity), the plane z =
// 0 centered on the ORF's origin; view k sees the plane point (X, Y) at pixel c
// + f (X - C_k.x, Y - C_k.y) / Z.
struct PlaneTriangle {
  pv::Rectification r;
  std::array<pv::Image, 3> images;
};

PlaneTriangle make_plane_triangle() {
  PlaneTriangle t;
  t.r.rotation = glm::dmat3(1.0);
  t.r.centers = {glm::dvec3(-0.1, -0.05, -kDepth), glm::dvec3(0.12, -0.05, -kDepth), glm::dvec3(0.0, 0.14, -kDepth)};
  t.r.K = glm::dmat3(kF, 0, 0, 0, kF, 0, (kW - 1) / 2.0, (kH - 1) / 2.0, 1);
  t.r.width = kW;
  t.r.height = kH;
  t.r.views = {0, 1, 2};
  // A smooth random texture over the plane, 200 texels per unit.
  constexpr double kTexels = 200.0;
  const int side = int(2 * kHalf * kTexels);
  cv::Mat texture(side, side, CV_32F);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.1f, 0.9f);
  for (int i = 0; i < int(texture.total()); ++i) texture.at<float>(i) = u(rng);
  cv::GaussianBlur(texture, texture, cv::Size(0, 0), 1.5);
  cv::normalize(texture, texture, 0.05, 0.95, cv::NORM_MINMAX);
  for (int k = 0; k < 3; ++k) {
    cv::Mat mapx(kH, kW, CV_32F), mapy(kH, kW, CV_32F), grey;
    pv::Image& image = t.images[k];
    image.width = kW;
    image.height = kH;
    image.rgba.assign(size_t(kW) * kH * 4, 0.0f);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const double X = (x - t.r.K[2][0]) * kDepth / kF + t.r.centers[k].x;
        const double Y = (y - t.r.K[2][1]) * kDepth / kF + t.r.centers[k].y;
        mapx.at<float>(y, x) = float((X + kHalf) * kTexels);
        mapy.at<float>(y, x) = float((Y + kHalf) * kTexels);
      }
    cv::remap(texture, grey, mapx, mapy, cv::INTER_CUBIC, cv::BORDER_CONSTANT, 0);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const float tx = mapx.at<float>(y, x) / float(kTexels) - float(kHalf);
        const float ty = mapy.at<float>(y, x) / float(kTexels) - float(kHalf);
        if (std::abs(tx) > 0.9 * kHalf || std::abs(ty) > 0.7 * kHalf) continue;  // the object: a rectangle
        float* p = &image.rgba[(size_t(y) * kW + size_t(x)) * 4];
        p[0] = p[1] = p[2] = grey.at<float>(y, x);
        p[3] = 1.0f;
      }
  }
  return t;
}

TEST(IbrTriangleDepth, PlaneAtKnownDepthWithinHalfPixel) {
  const PlaneTriangle t = make_plane_triangle();
  pv::TriangleDepthStats stats;
  const auto s = pv::triangle_inverse_depth(t.r, t.images, {}, &stats);
  double longest = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      longest = std::max(longest, kF * glm::length(glm::dvec2(t.r.centers[i] - t.r.centers[j])));
  for (int k = 0; k < 3; ++k) {
    int object = 0, within = 0;
    for (size_t i = 0; i < s[k].size(); ++i) {
      const bool inside = t.images[k].rgba[i * 4 + 3] > 0.0f;
      if (!inside) {
        EXPECT_TRUE(std::isnan(s[k][i])) << "view " << k << " pixel " << i << " is outside the object";
        continue;
      }
      ++object;
      // The longest baseline's disparity error, pixels.
      if (std::isfinite(s[k][i]) && std::abs(s[k][i] - 1.0 / kDepth) * longest <= 0.5) ++within;
    }
    ASSERT_GT(object, 10000);
    EXPECT_GT(double(within) / object, 0.97) << "view " << k << ": " << within << " of " << object;
    EXPECT_GT(stats.checked[k], object / 2) << "view " << k;
  }
  EXPECT_GT(stats.object_radius, 0.0);
}

TEST(IbrTriangleDepth, RejectsImagesOfAnotherSize) {
  PlaneTriangle t = make_plane_triangle();
  t.images[1].width = kW / 2;
  t.images[1].rgba.resize(size_t(kW / 2) * kH * 4);
  try {
    pv::triangle_inverse_depth(t.r, t.images);
    FAIL() << "expected an InputError";
  } catch (const pv::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rectified view 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("320x240"), std::string::npos) << e.what();
  }
}

}  // namespace
