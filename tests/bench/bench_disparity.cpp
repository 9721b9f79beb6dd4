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

#include <opencv2/imgcodecs.hpp>

#include "bench_setup.h"
#include "core/error.h"
#include "ibr/disparity.h"
#include "eval/disparity_errors.h"

namespace {

struct Score {
  double bad1 = 0, bad2 = 0, density = 0, bad1_dense = 0;  // percent
  double bad2_right = 0;  // bad > 2 px right of the first `first_column` columns, percent
};

int first_column = 0;  // SGBM's left band: min + number of disparities

// Over the pixels with known truth: an unknown estimate (NaN) counts as bad.
Score score(const std::vector<float>& d, const std::vector<float>& truth, int width) {
  const pv::DisparityErrors all = pv::measure_disparity(d, truth, width);
  const pv::DisparityErrors right = pv::measure_disparity(d, truth, width, first_column);
  return {pv::percent(all.over_1px, all.known), pv::percent(all.over_2px, all.known),
          pv::percent(all.estimated, all.known), pv::percent(all.estimated_over_1px, all.estimated),
          pv::percent(right.over_2px, right.known)};
}

double median_ms(int runs, const std::function<void()>& f) {
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

void report(const char* name, const Score& s, double ms, const std::string& extra = "") {
  std::printf(
      "%-26s bad>1px %6.2f%%  bad>2px %6.2f%%  density %6.2f%%  "
      "bad>1px where estimated %6.2f%%  "
      "bad>2px at x>=%d %6.2f%%  %7.1f ms%s\n",
      name, s.bad1, s.bad2, s.density, s.bad1_dense, first_column, s.bad2_right, ms, extra.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "/usr/share/doc/opencv-doc/examples/data";
  const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  // Before imread, which warns on stderr for each missing file: one line, exit 2.
  for (const char* name : {"/aloeL.jpg", "/aloeR.jpg", "/aloeGT.png"})
    pv::bench::require_file("bench_disparity", dir + name, "apt-get install opencv-doc, or name the folder holding it");
  const cv::Mat l = cv::imread(dir + "/aloeL.jpg", cv::IMREAD_GRAYSCALE);
  const cv::Mat r = cv::imread(dir + "/aloeR.jpg", cv::IMREAD_GRAYSCALE);
  const cv::Mat gt = cv::imread(dir + "/aloeGT.png", cv::IMREAD_UNCHANGED);
  if (l.empty() || r.empty() || gt.empty() || gt.type() != CV_8UC1) {
    std::fprintf(stderr,
                 "bench_disparity: %s: aloeL.jpg, aloeR.jpg, aloeGT.png (8-bit) needed "
                 "(apt-get install opencv-doc)\n",
                 dir.c_str());
    return 2;
  }
  std::vector<float> truth;
  gt.reshape(1, 1).convertTo(truth, CV_32F);
  double lo = 0, hi = 0;
  cv::minMaxLoc(gt, &lo, &hi, nullptr, nullptr, gt > 0);
  std::printf(
      "Aloe: %dx%d, truth known at %.1f%% of the pixels, truth "
      "%.0f..%.0f px (%.0f%% of the width)\n",
      l.cols, l.rows, 100.0 * cv::countNonZero(gt) / double(gt.total()), lo, hi, 100.0 * hi / l.cols);

  pv::DisparityOptions options;
  options.num_disparities = int(std::ceil((hi + 8) / 16.0)) * 16;
  first_column = options.min_disparity + options.num_disparities;
  const pv::GrayImage gl = pv::gray_from_u8(l.data, l.cols, l.rows, 1);
  const pv::GrayImage gr = pv::gray_from_u8(r.data, r.cols, r.rows, 1);

  // Plain StereoSGBM: the same parameters, its own left-right check (disp12MaxDiff = 1).
  std::vector<float> plain;
  const double sgbm_ms = median_ms(runs, [&] { plain = pv::plain_sgbm_disparity(gl, gr, options); });
  std::printf("num_disparities %d, block %d, %d runs (times: medians)\n", options.num_disparities, options.block_size,
              runs);
  report("StereoSGBM (OpenCV)", score(plain, truth, gt.cols), sgbm_ms);

  pv::DisparityOptions raw = options;
  raw.anchors = false;
  raw.refine = false;
  pv::DisparityResult c;
  const double c_ms = median_ms(runs, [&] { c = pv::compute_disparity(gl, gr, raw); });
  report("ours, SGBM + check only", score(c.disparity, truth, gt.cols), c_ms);

  pv::DisparityOptions no_anchors = options;
  no_anchors.anchors = false;
  pv::DisparityResult a;
  const double a_ms = median_ms(runs, [&] { a = pv::compute_disparity(gl, gr, no_anchors); });
  report("ours, no anchors", score(a.disparity, truth, gt.cols), a_ms);

  pv::DisparityResult b;
  const double b_ms = median_ms(runs, [&] { b = pv::compute_disparity(gl, gr, options); });
  // How right the anchors themselves are.
  int anchors_bad = 0, anchors_known = 0;
  for (const pv::Anchor& an : b.anchors) {
    const int t = gt.at<std::uint8_t>(int(an.y), int(an.x));
    if (t == 0) continue;
    ++anchors_known;
    anchors_bad += std::abs(an.disparity - float(t)) > 1.0f;
  }
  report("ours, with anchors", score(b.disparity, truth, gt.cols), b_ms,
         "  (" + std::to_string(b.anchors.size()) + " anchors of " + std::to_string(b.corners) + " corners; " +
             std::to_string(anchors_bad) + " of " + std::to_string(anchors_known) + " with truth off by > 1 px)");
  return 0;
}
