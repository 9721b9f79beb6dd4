// polyview ibr: disparity of a rectified pair (see disparity.h). Steps: SGBM
// both ways, the left-right check, anchors by NCC along the row, then an
// edge-aware confidence-weighted global smoothing that fills the rejected
// pixels, with the anchors as (written-back) hard constraints.
#include "ibr/disparity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc/edge_filter.hpp>

#include "core/error.h"

namespace pv {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Sizes that disagree are the caller's broken invariant (a rectified pair is made the same size,
// a mask for its image), not bad input: RuntimeFailure, as pbrt-v4 CHECKs them.
[[noreturn]] void broken(const std::string& name, const std::string& message) {
  throw RuntimeFailure("disparity: broken invariant: " + format_diagnostic("", name, message));
}

void check_gray(const GrayImage& image, const char* name) {
  if (image.width <= 0 || image.height <= 0)
    throw InputError("", name, "empty image; expected a width and height of at least 1 pixel");
  if (image.values.size() != size_t(image.width) * size_t(image.height))
    broken(name, "has " + std::to_string(image.values.size()) +
                     " values; expected width*height = " + std::to_string(size_t(image.width) * size_t(image.height)));
}

void check_inputs(const GrayImage& left, const GrayImage& right, const DisparityOptions& o, const Mask& left_mask,
                  const Mask& right_mask) {
  check_gray(left, "left image");
  check_gray(right, "right image");
  if (left.width != right.width || left.height != right.height)
    broken("right image", "is " + std::to_string(right.width) + "x" + std::to_string(right.height) +
                              "; expected the left image's size " + std::to_string(left.width) + "x" +
                              std::to_string(left.height) + " (a rectified pair)");
  const size_t n = left.values.size();
  if (!left_mask.empty() && left_mask.size() != n)
    broken("left mask", "has " + std::to_string(left_mask.size()) + " values; expected " + std::to_string(n));
  if (!right_mask.empty() && right_mask.size() != n)
    broken("right mask", "has " + std::to_string(right_mask.size()) + " values; expected " + std::to_string(n));
  if (o.num_disparities <= 0) throw InputError("", "num_disparities", "is not positive; expected > 0");
  if (o.block_size < 1 || o.block_size % 2 == 0)
    throw InputError("", "block_size", "is even or not positive; expected an odd size > 0");
  if (o.anchor_window < 3 || o.anchor_window % 2 == 0)
    throw InputError("", "anchor_window", "is even or less than 3; expected an odd size >= 3");
}

cv::Mat to_u8(const GrayImage& image) {
  cv::Mat f(image.height, image.width, CV_32F, const_cast<float*>(image.values.data()));
  cv::Mat u8;
  f.convertTo(u8, CV_8U, 255.0);
  return u8;
}

bool inside(const Mask& mask, int width, int x, int y) {
  return mask.empty() || mask[size_t(y) * size_t(width) + size_t(x)] != 0;
}

int rounded_range(const DisparityOptions& o) { return (o.num_disparities + 15) / 16 * 16; }

// SGBM disparities (pixels, float; NaN = none) of `a` against `b`, `a` being
// the reference view.
// lr_check: SGBM's own disp12MaxDiff (-1 = none).
cv::Mat sgbm(const cv::Mat& a, const cv::Mat& b, const DisparityOptions& o, int lr_check = -1) {
  const int area = o.block_size * o.block_size;
  auto matcher = cv::StereoSGBM::create(o.min_disparity, rounded_range(o), o.block_size, 8 * area, 32 * area, lr_check,
                                        63, o.uniqueness, 100, 2, cv::StereoSGBM::MODE_SGBM_3WAY);
  cv::Mat fixed, out(a.size(), CV_32F);
  matcher->compute(a, b, fixed);
  for (int y = 0; y < a.rows; ++y)
    for (int x = 0; x < a.cols; ++x) {
      const int v = fixed.at<short>(y, x);
      out.at<float>(y, x) = v < o.min_disparity * 16 ? kNaN : float(v) / 16.0f;
    }
  return out;
}

// Best NCC position of `templ` along the strip; returns the index and fills the
// curve.
int best_along(const cv::Mat& strip, const cv::Mat& templ, std::vector<float>& curve) {
  cv::Mat scores;
  cv::matchTemplate(strip, templ, scores, cv::TM_CCOEFF_NORMED);
  curve.assign(scores.ptr<float>(0), scores.ptr<float>(0) + scores.cols);
  for (float& c : curve)
    if (!std::isfinite(c)) c = -1.0f;
  return int(std::max_element(curve.begin(), curve.end()) - curve.begin());
}

// Matches the corner (x, y) of `a` along row y of `b` for x_b = x - sign*d, d
// in the range. Returns the integer x_b, or -1; fills the curve.
int match_row(const cv::Mat& a, const cv::Mat& b, int x, int y, int sign, const DisparityOptions& o,
              std::vector<float>& curve, int& lo) {
  const int h = o.anchor_window / 2;
  const int d0 = o.min_disparity, d1 = o.min_disparity + o.num_disparities - 1;
  lo = std::max(h, sign > 0 ? x - d1 : x + d0);
  const int hi = std::min(b.cols - 1 - h, sign > 0 ? x - d0 : x + d1);
  if (hi - lo < 2) return -1;
  const cv::Mat templ = a(cv::Rect(x - h, y - h, o.anchor_window, o.anchor_window));
  const cv::Mat strip = b(cv::Rect(lo - h, y - h, hi - lo + o.anchor_window, o.anchor_window));
  return lo + best_along(strip, templ, curve);
}

}  // namespace

std::vector<Anchor> match_anchors(const GrayImage& left, const GrayImage& right, const DisparityOptions& o,
                                  const Mask& left_mask, const Mask& right_mask, int* corners_out) {
  check_inputs(left, right, o, left_mask, right_mask);
  const cv::Mat l8 = to_u8(left), r8 = to_u8(right);
  cv::Mat mask;
  // Corners whose window leaves the mask are not taken: there the window holds
  // the silhouette, whose edge is not where the texture is in the other view
  // (it is rounded to whole pixels).
  if (!left_mask.empty()) {
    const cv::Mat m(left.height, left.width, CV_8U, const_cast<std::uint8_t*>(left_mask.data()));
    cv::erode(m != 0, mask, cv::Mat::ones(o.anchor_window, o.anchor_window, CV_8U));
  }
  // The same in the right view, for the windows of the match and its two
  // neighbours (the sub-pixel fit).
  cv::Mat right_inside;
  if (!right_mask.empty()) {
    const cv::Mat m(right.height, right.width, CV_8U, const_cast<std::uint8_t*>(right_mask.data()));
    cv::erode(m != 0, right_inside, cv::Mat::ones(o.anchor_window, o.anchor_window + 2, CV_8U));
  }
  std::vector<cv::Point2f> corners;
  cv::goodFeaturesToTrack(l8, corners, o.max_anchors, o.corner_quality, o.corner_distance, mask, 3);
  if (corners_out) *corners_out = int(corners.size());

  const int h = o.anchor_window / 2;
  std::vector<Anchor> anchors;
  std::vector<float> curve, back;
  for (const cv::Point2f& c : corners) {
    const int x = int(std::lround(c.x)), y = int(std::lround(c.y));
    if (x < h || y < h || x >= left.width - h || y >= left.height - h) continue;
    int lo = 0;
    const int xr = match_row(l8, r8, x, y, +1, o, curve, lo);
    if (xr < 0) continue;
    const int i = xr - lo;
    // Distinct: the best NCC beats everything outside +-2 px of it by the
    // margin.
    float second = -1.0f;
    for (int k = 0; k < int(curve.size()); ++k)
      if (std::abs(k - i) > 2) second = std::max(second, curve[k]);
    if (curve[i] < o.anchor_min_ncc || curve[i] - second < o.anchor_margin) continue;
    if (!right_inside.empty() && !right_inside.at<std::uint8_t>(y, xr)) continue;
    // Consistent: matching back from the right lands on the corner.
    int back_lo = 0;
    const int xl = match_row(r8, l8, xr, y, -1, o, back, back_lo);
    if (xl < 0 || std::abs(xl - x) > o.anchor_tolerance) continue;
    // Sub-pixel: a parabola through the NCC peak and its neighbours.
    float offset = 0.0f;
    if (i > 0 && i + 1 < int(curve.size())) {
      const float den = curve[i - 1] - 2.0f * curve[i] + curve[i + 1];
      if (den < 0.0f) offset = std::clamp(0.5f * (curve[i - 1] - curve[i + 1]) / den, -0.5f, 0.5f);
    }
    anchors.push_back({float(x), float(y), float(x) - (float(xr) + offset), curve[i]});
  }
  return anchors;
}

namespace {

GrayImage mirrored(const GrayImage& image) {
  GrayImage out = image;
  for (int y = 0; y < image.height; ++y)
    std::reverse(out.values.begin() + ptrdiff_t(y) * image.width, out.values.begin() + ptrdiff_t(y + 1) * image.width);
  return out;
}

Mask mirrored(const Mask& mask, int width) {
  Mask out = mask;
  for (size_t row = 0; row + size_t(width) <= out.size(); row += size_t(width))
    std::reverse(out.begin() + ptrdiff_t(row), out.begin() + ptrdiff_t(row) + width);
  return out;
}

void mirror_result(DisparityResult& r) {
  for (size_t row = 0; row < r.disparity.size(); row += size_t(r.width)) {
    std::reverse(r.disparity.begin() + ptrdiff_t(row), r.disparity.begin() + ptrdiff_t(row) + r.width);
    std::reverse(r.checked.begin() + ptrdiff_t(row), r.checked.begin() + ptrdiff_t(row) + r.width);
  }
  for (Anchor& a : r.anchors) a.x = float(r.width - 1) - a.x;
}

// A reference view's disparities d0 and their confidences (0 = none, 1 = checked, anchors more).
struct Confident {
  cv::Mat conf, d0;
};

// 2. Left-right check: the other view's disparity at x - d agrees with d.
Confident left_right_check(const cv::Mat& d_ref, const cv::Mat& d_other, const DisparityOptions& o,
                           const Mask& ref_mask, const Mask& other_mask, int w, int hgt, DisparityResult& result) {
  Confident c{cv::Mat(hgt, w, CV_32F, 0.0f), cv::Mat(hgt, w, CV_32F, 0.0f)};
  for (int y = 0; y < hgt; ++y)
    for (int x = 0; x < w; ++x) {
      const float d = d_ref.at<float>(y, x);
      if (!std::isfinite(d) || !inside(ref_mask, w, x, y)) continue;
      const int xr = int(std::lround(float(x) - d));
      if (xr < 0 || xr >= w || !inside(other_mask, w, xr, y)) continue;
      // The other view's map has no values in its last min + range columns
      // (its search would leave the image): there the value stands unchecked,
      // as SGBM's own check leaves it.
      const float d_back = d_other.at<float>(y, xr);
      const bool unchecked = xr >= w - o.min_disparity - rounded_range(o);
      if (!unchecked && (!std::isfinite(d_back) || std::abs(d_back - d) > o.lr_tolerance)) continue;
      c.conf.at<float>(y, x) = 1.0f;
      c.d0.at<float>(y, x) = d;
      ++result.consistent_pixels;
    }
  return c;
}

// 3. Anchors: they reject disagreeing SGBM pixels of their colour nearby, then take their place.
void apply_anchors(const GrayImage& ref, const std::vector<Anchor>& anchors, const DisparityOptions& o, Confident& c) {
  const int w = ref.width, hgt = ref.height;
  for (const Anchor& a : anchors) {
    const int ax = int(a.x), ay = int(a.y);
    const float grey = ref.values[size_t(ay) * size_t(w) + size_t(ax)];
    for (int y = std::max(0, ay - o.anchor_radius); y <= std::min(hgt - 1, ay + o.anchor_radius); ++y)
      for (int x = std::max(0, ax - o.anchor_radius); x <= std::min(w - 1, ax + o.anchor_radius); ++x)
        if (c.conf.at<float>(y, x) > 0.0f &&
            std::abs(ref.values[size_t(y) * size_t(w) + size_t(x)] - grey) < o.anchor_color &&
            std::abs(c.d0.at<float>(y, x) - a.disparity) > o.anchor_reject)
          c.conf.at<float>(y, x) = 0.0f;
  }
  for (const Anchor& a : anchors) {
    c.conf.at<float>(int(a.y), int(a.x)) = o.anchor_weight;
    c.d0.at<float>(int(a.y), int(a.x)) = a.disparity;
  }
}

// 4. Refinement: min sum c (d - d0)^2 + lambda * edge-aware smoothness, as the ratio of the
// smoothed c*d0 and the smoothed c (a normalised fast global smoother, guided by the reference
// view); NaN where no confident pixel reaches.
cv::Mat refined(const GrayImage& ref, const Confident& c, const DisparityOptions& o) {
  const cv::Mat guide = to_u8(ref);
  cv::Mat num, den;
  cv::ximgproc::fastGlobalSmootherFilter(guide, c.d0.mul(c.conf), num, o.smooth_lambda, o.smooth_sigma_color);
  cv::ximgproc::fastGlobalSmootherFilter(guide, c.conf, den, o.smooth_lambda, o.smooth_sigma_color);
  cv::Mat filled = num / cv::max(den, 1e-30);
  filled.setTo(kNaN, den < 1e-12);
  return filled;
}

// Steps 2-5 for the reference view `ref` of a pair whose SGBM maps are d_ref
// (ref's) and d_other (the other view's, mirrored back), `other` lying to the
// reference's right (x_other = x_ref - d).
DisparityResult refine_reference(const GrayImage& ref, const GrayImage& other, const cv::Mat& d_ref,
                                 const cv::Mat& d_other, const DisparityOptions& o, const Mask& ref_mask,
                                 const Mask& other_mask) {
  const int w = ref.width, hgt = ref.height;
  DisparityResult result;
  result.width = w;
  result.height = hgt;
  Confident c = left_right_check(d_ref, d_other, o, ref_mask, other_mask, w, hgt, result);
  if (o.anchors) result.anchors = match_anchors(ref, other, o, ref_mask, other_mask, &result.corners);
  apply_anchors(ref, result.anchors, o, c);
  const cv::Mat filled = o.refine ? refined(ref, c, o) : cv::Mat();

  // 5. Output: consistent SGBM pixels as they are, the rest refined; anchors exactly.
  result.disparity.assign(size_t(w) * size_t(hgt), kNaN);
  result.checked.assign(size_t(w) * size_t(hgt), 0);
  for (int y = 0; y < hgt; ++y)
    for (int x = 0; x < w; ++x) {
      if (!inside(ref_mask, w, x, y)) continue;
      const size_t i = size_t(y) * size_t(w) + size_t(x);
      if (c.conf.at<float>(y, x) > 0.0f)
        result.disparity[i] = c.d0.at<float>(y, x), result.checked[i] = 1;
      else if (o.refine)
        result.disparity[i] = filled.at<float>(y, x);
    }
  return result;
}

}  // namespace

DisparityResult compute_disparity(const GrayImage& left, const GrayImage& right, const DisparityOptions& o,
                                  const Mask& left_mask, const Mask& right_mask) {
  return compute_pair_disparity(left, right, o, left_mask, right_mask, false).left;
}

PairDisparity compute_pair_disparity(const GrayImage& left, const GrayImage& right, const DisparityOptions& o,
                                     const Mask& left_mask, const Mask& right_mask, bool both) {
  check_inputs(left, right, o, left_mask, right_mask);
  // 1. SGBM with the left view as reference, and with the right one (both
  // images mirrored, so the right view is the mirrored pair's left).
  const cv::Mat l8 = to_u8(left), r8 = to_u8(right);
  cv::Mat lf, rf, dr, dr_mirrored, dl_mirrored;
  cv::flip(l8, lf, 1);
  cv::flip(r8, rf, 1);
  const cv::Mat dl = sgbm(l8, r8, o);
  dr_mirrored = sgbm(rf, lf, o);
  cv::flip(dr_mirrored, dr, 1);
  PairDisparity out;
  out.left = refine_reference(left, right, dl, dr, o, left_mask, right_mask);
  if (both) {
    cv::flip(dl, dl_mirrored, 1);
    out.right = refine_reference(mirrored(right), mirrored(left), dr_mirrored, dl_mirrored, o,
                                 mirrored(right_mask, right.width), mirrored(left_mask, left.width));
    mirror_result(out.right);
  }
  return out;
}

std::vector<float> plain_sgbm_disparity(const GrayImage& left, const GrayImage& right, const DisparityOptions& o) {
  check_inputs(left, right, o, {}, {});
  const cv::Mat d = sgbm(to_u8(left), to_u8(right), o, 1);
  return std::vector<float>(d.begin<float>(), d.end<float>());
}

GrayImage gray_from_u8(const std::uint8_t* pixels, int width, int height, int channels) {
  if (!pixels || width <= 0 || height <= 0)
    throw InputError("", "image", "empty image; expected a width and height of at least 1 pixel");
  if (channels != 1 && channels != 3 && channels != 4)
    throw InputError("", "image", "has " + std::to_string(channels) + " channels; expected 1, 3 or 4");
  GrayImage g{width, height, std::vector<float>(size_t(width) * size_t(height))};
  for (size_t i = 0; i < g.values.size(); ++i) {
    const std::uint8_t* p = pixels + i * size_t(channels);
    const float v = channels == 1 ? p[0] : 0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2];
    g.values[i] = v / 255.0f;
  }
  return g;
}

GrayImage gray_from_image(const Image& image) {
  if (image.width <= 0 || image.height <= 0)
    throw InputError("", "image", "empty image; expected a width and height of at least 1 pixel");
  if (image.rgba.size() != size_t(image.width) * size_t(image.height) * 4)
    broken("image", "has " + std::to_string(image.rgba.size()) + " values; expected width*height*4 RGBA values");
  GrayImage g{image.width, image.height, std::vector<float>(size_t(image.width) * size_t(image.height))};
  for (size_t i = 0; i < g.values.size(); ++i) {
    const float* p = &image.rgba[i * 4];
    const float luma = 0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2];
    g.values[i] = std::clamp(p[3] > 1e-6f ? luma / p[3] : 0.0f, 0.0f, 1.0f);
  }
  return g;
}

}  // namespace pv
