// Disparity of a rectified pair: a synthetic textured plane at known depth (d =
// f*|B|/Z), the anchor matcher on it, bad input, and Middlebury's Aloe pair
// against plain StereoSGBM.
#include <cmath>
#include <filesystem>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "ibr/disparity.h"
#include "eval/disparity_errors.h"
#include "required_data.h"

namespace {

// A rectified pair of a fronto-parallel textured plane (the object, masked)
// over black.
struct SyntheticPair {
  pv::GrayImage left, right;
  pv::Mask left_mask, right_mask;
  float disparity = 0;
};

constexpr int kW = 320, kH = 240, kX0 = 80, kX1 = 280, kY0 = 40, kY1 = 200;

SyntheticPair make_pair(double focal, double baseline, double depth) {
  SyntheticPair p;
  p.disparity = float(focal * std::abs(baseline) / depth);
  // Random texture, smoothed so that bilinear resampling is accurate to well
  // under 0.1 px.
  cv::Mat noise(kH, kW + 64, CV_32F);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.1f, 0.9f);
  for (int y = 0; y < noise.rows; ++y)
    for (int x = 0; x < noise.cols; ++x) noise.at<float>(y, x) = u(rng);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 1.2);
  cv::normalize(noise, noise, 0.05, 0.95, cv::NORM_MINMAX);
  // Left(x) = T(x + 16); Right(x) = T(x + 16 + d), so Left(x) = Right(x - d).
  cv::Mat mapx(kH, kW, CV_32F), mapy(kH, kW, CV_32F), l, r;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) mapx.at<float>(y, x) = float(x + 16), mapy.at<float>(y, x) = float(y);
  cv::remap(noise, l, mapx, mapy, cv::INTER_LINEAR);
  mapx += p.disparity;
  cv::remap(noise, r, mapx, mapy, cv::INTER_CUBIC);
  p.left = {kW, kH, std::vector<float>(size_t(kW) * kH, 0.0f)};
  p.right = p.left;
  p.left_mask.assign(size_t(kW) * kH, 0);
  p.right_mask = p.left_mask;
  for (int y = kY0; y < kY1; ++y)
    for (int x = 0; x < kW; ++x) {
      const size_t i = size_t(y) * kW + size_t(x);
      if (x >= kX0 && x < kX1) p.left.values[i] = l.at<float>(y, x), p.left_mask[i] = 1;
      const double xo = x + p.disparity;  // the object point seen at right pixel x
      if (xo >= kX0 && xo < kX1) p.right.values[i] = r.at<float>(y, x), p.right_mask[i] = 1;
    }
  return p;
}

TEST(IbrDisparity, PlaneAtKnownDepthWithinHalfPixel) {
  // f = 500 px, |B| = 0.25, Z = 10: d = 12.5 px.
  const SyntheticPair p = make_pair(500.0, -0.25, 10.0);
  pv::DisparityOptions o;
  o.num_disparities = 32;
  for (bool anchors : {false, true}) {
    o.anchors = anchors;
    const pv::DisparityResult r = pv::compute_disparity(p.left, p.right, o, p.left_mask, p.right_mask);
    ASSERT_EQ(r.width, kW);
    int inside = 0, off = 0, unknown = 0;
    double worst = 0;
    for (size_t i = 0; i < r.disparity.size(); ++i) {
      if (!p.left_mask[i]) {
        EXPECT_TRUE(std::isnan(r.disparity[i])) << "outside the mask at " << i;
        continue;
      }
      ++inside;
      if (std::isnan(r.disparity[i])) {
        ++unknown;
        continue;
      }
      const double e = std::abs(r.disparity[i] - p.disparity);
      worst = std::max(worst, e);
      off += e > 0.5;
    }
    EXPECT_EQ(unknown, 0) << "anchors " << anchors;
    EXPECT_EQ(off, 0) << "anchors " << anchors << ": " << off << " of " << inside
                      << " mask pixels off by > 0.5 px; worst " << worst;
  }
}

TEST(IbrDisparity, AnchorsMatchTheSyntheticPair) {
  const SyntheticPair p = make_pair(500.0, 0.25, 12.0);  // d = 10.4 px
  pv::DisparityOptions o;
  o.num_disparities = 32;
  int corners = 0;
  const std::vector<pv::Anchor> anchors = pv::match_anchors(p.left, p.right, o, p.left_mask, p.right_mask, &corners);
  EXPECT_GT(corners, 100);
  EXPECT_GT(anchors.size(), size_t(corners) / 4) << "kept " << anchors.size() << " of " << corners;
  for (const pv::Anchor& a : anchors) {
    EXPECT_NEAR(a.disparity, p.disparity, 0.5) << "anchor at " << a.x << "," << a.y;
    EXPECT_TRUE(p.left_mask[size_t(a.y) * kW + size_t(a.x)]);
    EXPECT_GE(a.ncc, o.anchor_min_ncc);
  }
}

TEST(IbrDisparity, BadInputThrowsInputError) {
  const SyntheticPair p = make_pair(500.0, 0.25, 10.0);
  EXPECT_THROW(pv::compute_disparity(pv::GrayImage{}, p.right), pv::InputError);
  EXPECT_THROW(pv::compute_disparity(p.left, pv::GrayImage{}), pv::InputError);
  pv::DisparityOptions even_block;
  even_block.block_size = 4;
  EXPECT_THROW(pv::compute_disparity(p.left, p.right, even_block), pv::InputError);
  EXPECT_THROW(pv::gray_from_image(pv::Image{}), pv::InputError);
}

// Sizes that disagree are the caller's bug, not the user's input (issue 19: pbrt-v4's CHECK).
TEST(IbrDisparity, SizesThatDisagreeAreABrokenInvariant) {
  const SyntheticPair p = make_pair(500.0, 0.25, 10.0);
  pv::GrayImage small{kW / 2, kH, std::vector<float>(size_t(kW / 2) * kH, 0.5f)};
  EXPECT_THROW(pv::compute_disparity(p.left, small), pv::RuntimeFailure);
  EXPECT_THROW(pv::match_anchors(p.left, small), pv::RuntimeFailure);
  pv::GrayImage short_values = p.left;
  short_values.values.pop_back();
  EXPECT_THROW(pv::compute_disparity(short_values, p.right), pv::RuntimeFailure);
  EXPECT_THROW(pv::compute_disparity(p.left, p.right, {}, pv::Mask(10, 1)), pv::RuntimeFailure);
  pv::Image short_rgba;
  short_rgba.width = short_rgba.height = 2;
  short_rgba.rgba.assign(15, 0.0f);
  EXPECT_THROW(pv::gray_from_image(short_rgba), pv::RuntimeFailure);
  try {
    pv::compute_disparity(p.left, small);
    ADD_FAILURE() << "no exception";
  } catch (const pv::RuntimeFailure& e) {
    EXPECT_NE(std::string(e.what()).find("160x240"), std::string::npos) << e.what();
  }
}

// Middlebury Aloe (Debian's opencv-doc): ours no worse than plain StereoSGBM at
// 1 and 2 px.
TEST(IbrDisparity, AloeNoWorseThanStereoSGBM) {
  const std::string dir = "/usr/share/doc/opencv-doc/examples/data";
  if (!std::filesystem::exists(dir + "/aloeGT.png"))
    PV_SKIP_UNLESS_REQUIRED(dir << "/aloe{L,R}.jpg, aloeGT.png missing: apt-get install opencv-doc (scripts/setup.sh)");
  const cv::Mat l = cv::imread(dir + "/aloeL.jpg", cv::IMREAD_GRAYSCALE);
  const cv::Mat r = cv::imread(dir + "/aloeR.jpg", cv::IMREAD_GRAYSCALE);
  const cv::Mat gt = cv::imread(dir + "/aloeGT.png", cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(l.empty() || r.empty() || gt.empty());
  pv::DisparityOptions o;
  o.num_disparities = 224;  // the truth runs 43..211 px
  const pv::GrayImage gl = pv::gray_from_u8(l.data, l.cols, l.rows, 1);
  const pv::GrayImage gr = pv::gray_from_u8(r.data, r.cols, r.rows, 1);
  std::vector<float> truth;
  gt.reshape(1, 1).convertTo(truth, CV_32F);
  const pv::DisparityErrors sgbm = pv::measure_disparity(pv::plain_sgbm_disparity(gl, gr, o), truth, gt.cols);
  const pv::DisparityErrors ours = pv::measure_disparity(pv::compute_disparity(gl, gr, o).disparity, truth, gt.cols);
  EXPECT_LE(ours.over_1px, sgbm.over_1px) << "bad > 1 px: ours " << pv::percent(ours.over_1px, ours.known)
                                          << "%, StereoSGBM " << pv::percent(sgbm.over_1px, sgbm.known) << "%";
  EXPECT_LE(ours.over_2px, sgbm.over_2px) << "bad > 2 px: ours " << pv::percent(ours.over_2px, ours.known)
                                          << "%, StereoSGBM " << pv::percent(sgbm.over_2px, sgbm.known) << "%";
}

}  // namespace
