// polyview bench: disparity on real stereo with ground truth (issue 7) —
// Middlebury's Aloe pair from Debian's opencv-doc. Bad-pixel rates at 1 and 2
// px over the pixels with known truth, for plain StereoSGBM, ours without
// anchors and ours with anchors, and the median time of each. Usage:
// bench_disparity [DATA_DIR] [RUNS]   (DATA_DIR holds aloeL.jpg, aloeR.jpg,
// aloeGT.png)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/error.h"
#include "ibr/disparity.h"

namespace {

struct Score {
  double bad1 = 0, bad2 = 0, density = 0, bad1_dense = 0; // percent
  double bad2_right =
      0; // bad > 2 px right of the first `first_column` columns, percent
};

int first_column = 0; // SGBM's left band: min + number of disparities

// Over the pixels with known truth: an unknown estimate (NaN) counts as bad.
Score score(const std::vector<float> &d, const cv::Mat &gt) {
  long known = 0, bad1 = 0, bad2 = 0, have = 0, bad1_have = 0, known_right = 0,
       bad2_right = 0;
  for (int y = 0; y < gt.rows; ++y)
    for (int x = 0; x < gt.cols; ++x) {
      const int t = gt.at<std::uint8_t>(y, x);
      if (t == 0)
        continue;
      ++known;
      const float e = d[size_t(y) * size_t(gt.cols) + size_t(x)];
      const double err = std::isfinite(e) ? std::abs(double(e) - t) : 1e9;
      bad1 += err > 1.0;
      bad2 += err > 2.0;
      if (x >= first_column)
        ++known_right, bad2_right += err > 2.0;
      if (std::isfinite(e))
        ++have, bad1_have += err > 1.0;
    }
  return {100.0 * double(bad1) / double(known),
          100.0 * double(bad2) / double(known),
          100.0 * double(have) / double(known),
          have ? 100.0 * double(bad1_have) / double(have) : 0.0,
          100.0 * double(bad2_right) / double(std::max(1L, known_right))};
}

double median_ms(int runs, const std::function<void()> &f) {
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    ms.push_back(std::chrono::duration<double, std::milli>(
                     std::chrono::steady_clock::now() - t0)
                     .count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

void report(const char *name, const Score &s, double ms,
            const std::string &extra = "") {
  std::printf("%-26s bad>1px %6.2f%%  bad>2px %6.2f%%  density %6.2f%%  "
              "bad>1px where estimated %6.2f%%  "
              "bad>2px at x>=%d %6.2f%%  %7.1f ms%s\n",
              name, s.bad1, s.bad2, s.density, s.bad1_dense, first_column,
              s.bad2_right, ms, extra.c_str());
}

} // namespace

int main(int argc, char **argv) {
  const std::string dir =
      argc > 1 ? argv[1] : "/usr/share/doc/opencv-doc/examples/data";
  const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const cv::Mat l = cv::imread(dir + "/aloeL.jpg", cv::IMREAD_GRAYSCALE);
  const cv::Mat r = cv::imread(dir + "/aloeR.jpg", cv::IMREAD_GRAYSCALE);
  const cv::Mat gt = cv::imread(dir + "/aloeGT.png", cv::IMREAD_UNCHANGED);
  if (l.empty() || r.empty() || gt.empty() || gt.type() != CV_8UC1) {
    std::fprintf(
        stderr,
        "bench_disparity: %s: aloeL.jpg, aloeR.jpg, aloeGT.png (8-bit) needed "
        "(apt-get install opencv-doc)\n",
        dir.c_str());
    return 2;
  }
  double lo = 0, hi = 0;
  cv::minMaxLoc(gt, &lo, &hi, nullptr, nullptr, gt > 0);
  std::printf("Aloe: %dx%d, truth known at %.1f%% of the pixels, truth "
              "%.0f..%.0f px (%.0f%% of the width)\n",
              l.cols, l.rows, 100.0 * cv::countNonZero(gt) / double(gt.total()),
              lo, hi, 100.0 * hi / l.cols);

  pv::DisparityOptions options;
  options.num_disparities = int(std::ceil((hi + 8) / 16.0)) * 16;
  first_column = options.min_disparity + options.num_disparities;
  const pv::GrayImage gl = pv::gray_from_u8(l.data, l.cols, l.rows, 1);
  const pv::GrayImage gr = pv::gray_from_u8(r.data, r.cols, r.rows, 1);

  // Plain StereoSGBM: the same parameters, its own left-right check
  // (disp12MaxDiff = 1).
  const int area = options.block_size * options.block_size;
  auto sgbm = cv::StereoSGBM::create(
      0, options.num_disparities, options.block_size, 8 * area, 32 * area, 1,
      63, options.uniqueness, 100, 2, cv::StereoSGBM::MODE_SGBM_3WAY);
  cv::Mat fixed;
  const double sgbm_ms = median_ms(runs, [&] { sgbm->compute(l, r, fixed); });
  std::vector<float> plain(size_t(l.total()));
  for (int y = 0; y < l.rows; ++y)
    for (int x = 0; x < l.cols; ++x) {
      const int v = fixed.at<short>(y, x);
      plain[size_t(y) * size_t(l.cols) + size_t(x)] =
          v < 0 ? NAN : float(v) / 16.0f;
    }
  std::printf("num_disparities %d, block %d, %d runs (times: medians)\n",
              options.num_disparities, options.block_size, runs);
  report("StereoSGBM (OpenCV)", score(plain, gt), sgbm_ms);

  pv::DisparityOptions raw = options;
  raw.anchors = false;
  raw.refine = false;
  pv::DisparityResult c;
  const double c_ms =
      median_ms(runs, [&] { c = pv::compute_disparity(gl, gr, raw); });
  report("ours, SGBM + check only", score(c.disparity, gt), c_ms);

  pv::DisparityOptions no_anchors = options;
  no_anchors.anchors = false;
  pv::DisparityResult a;
  const double a_ms =
      median_ms(runs, [&] { a = pv::compute_disparity(gl, gr, no_anchors); });
  report("ours, no anchors", score(a.disparity, gt), a_ms);

  pv::DisparityResult b;
  const double b_ms =
      median_ms(runs, [&] { b = pv::compute_disparity(gl, gr, options); });
  // How right the anchors themselves are.
  int anchors_bad = 0, anchors_known = 0;
  for (const pv::Anchor &an : b.anchors) {
    const int t = gt.at<std::uint8_t>(int(an.y), int(an.x));
    if (t == 0)
      continue;
    ++anchors_known;
    anchors_bad += std::abs(an.disparity - float(t)) > 1.0f;
  }
  report("ours, with anchors", score(b.disparity, gt), b_ms,
         "  (" + std::to_string(b.anchors.size()) + " anchors of " +
             std::to_string(b.corners) + " corners; " +
             std::to_string(anchors_bad) + " of " +
             std::to_string(anchors_known) + " with truth off by > 1 px)");
  return 0;
}
