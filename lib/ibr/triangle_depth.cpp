// Three-view depth of a rectified triangle (see triangle_depth.h).
//
// Geometry: rectified view i sees a point of depth Z (shared by the three
// views) at p_i, and view j at p_j = p_i + b_ij / Z with b_ij = (fx, fy) * (R_r
// (C_i - C_j))_xy. A pair is turned by the rotation M that takes b_ij to
// (-|b_ij|, 0), so i is the left view and j the right with d = x_i - x_j =
// |b_ij| / Z > 0 on a common row, and scaled by S. The right view is shifted
// right by m = S |b_ij| / Z_max so SGBM's search starts at 0: d' = S |b_ij| s -
// m.
#include "ibr/triangle_depth.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc/edge_filter.hpp>

#include "core/error.h"
#include "ibr/triangle_anchors.h"

namespace pv {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr std::array<std::array<int, 2>, 3> kPairs{{{0, 1}, {0, 2}, {1, 2}}};

glm::dvec2 baseline(const Rectification& r, int i, int j) {
  const glm::dvec3 b = r.rotation * (r.centers[i] - r.centers[j]);
  return {r.K[0][0] * b.x, r.K[1][1] * b.y};
}

float alpha_at(const Image& image, int x, int y) {
  return image.rgba[(size_t(y) * size_t(image.width) + size_t(x)) * 4 + 3];
}

// The object's radius: the widest angle, over the three views, between the ray
// to the ORF's origin and the rays to the corners of the mask's bounding box,
// as rho * sin.
double estimate_object_radius(const Rectification& r, const std::array<Image, 3>& images) {
  const glm::dmat3 Kinv = glm::inverse(r.K);
  double radius = 0.0;
  for (int k = 0; k < 3; ++k) {
    int x0 = images[k].width, y0 = images[k].height, x1 = -1, y1 = -1;
    for (int y = 0; y < images[k].height; ++y)
      for (int x = 0; x < images[k].width; ++x)
        if (alpha_at(images[k], x, y) > 0.0f)
          x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    if (x1 < 0) continue;
    const glm::dvec3 axis = glm::normalize(r.rotation * -r.centers[k]);
    double widest = 0.0;
    for (const glm::dvec2 c : {glm::dvec2(x0 - 0.5, y0 - 0.5), glm::dvec2(x1 + 0.5, y0 - 0.5),
                               glm::dvec2(x0 - 0.5, y1 + 0.5), glm::dvec2(x1 + 0.5, y1 + 0.5)}) {
      const glm::dvec3 ray = glm::normalize(Kinv * glm::dvec3(c, 1.0));
      widest = std::max(widest, std::acos(std::clamp(glm::dot(ray, axis), -1.0, 1.0)));
    }
    radius = std::max(radius, glm::length(r.centers[k]) * std::sin(std::min(widest, 1.5)));
  }
  return radius;
}

// A 2x3 affine map, rectified pixel -> matching pixel.
struct Affine {
  glm::dmat2 m{1.0};
  glm::dvec2 t{0.0};
  glm::dvec2 operator()(const glm::dvec2& p) const { return m * p + t; }
  cv::Mat mat() const { return (cv::Mat_<double>(2, 3) << m[0][0], m[1][0], t.x, m[0][1], m[1][1], t.y); }
};

struct WarpedView {
  GrayImage grey;
  Mask mask;
};

WarpedView warp_view(const Image& image, const Affine& a, int width, int height, double scale) {
  const GrayImage g = gray_from_image(image);
  cv::Mat grey(g.height, g.width, CV_32F, const_cast<float*>(g.values.data())),
      alpha(image.height, image.width, CV_32F);
  for (int i = 0; i < int(alpha.total()); ++i) alpha.at<float>(i) = image.rgba[size_t(i) * 4 + 3];
  cv::Mat smooth = grey;
  if (scale < 0.99) cv::GaussianBlur(grey, smooth, cv::Size(0, 0),
                                     0.4 / scale);  // against aliasing
  WarpedView out;
  out.grey = {width, height, std::vector<float>(size_t(width) * size_t(height), 0.0f)};
  cv::Mat g_out(height, width, CV_32F, out.grey.values.data()), a_out;
  cv::warpAffine(smooth, g_out, a.mat(), g_out.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
  cv::warpAffine(alpha, a_out, a.mat(), g_out.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
  out.mask.resize(out.grey.values.size());
  for (size_t i = 0; i < out.mask.size(); ++i) out.mask[i] = a_out.at<float>(int(i)) > 0.5f;
  return out;
}

// A view's estimate from one pair, in its rectified frame.
struct Estimate {
  std::vector<float> s;  // inverse depth, NaN = none
  std::vector<std::uint8_t> checked;
};

// Samples the pair's disparity map of one view back into its rectified frame.
Estimate sample_back(const DisparityResult& d, const Affine& a, const Image& view, double to_s, double shift) {
  Estimate e{std::vector<float>(size_t(view.width) * size_t(view.height), kNaN),
             std::vector<std::uint8_t>(size_t(view.width) * size_t(view.height), 0)};
  for (int y = 0; y < view.height; ++y)
    for (int x = 0; x < view.width; ++x) {
      if (!(alpha_at(view, x, y) > 0.0f)) continue;
      const glm::dvec2 q = a(glm::dvec2(x, y));
      const int qx = int(std::lround(q.x)), qy = int(std::lround(q.y));
      if (qx < 0 || qy < 0 || qx >= d.width || qy >= d.height) continue;
      const size_t i = size_t(qy) * size_t(d.width) + size_t(qx);
      if (!std::isfinite(d.disparity[i])) continue;
      const size_t o = size_t(y) * size_t(view.width) + size_t(x);
      e.s[o] = float((d.disparity[i] + shift) * to_s);
      e.checked[o] = d.checked[i];
    }
  return e;
}

// Confidence-weighted edge-aware fill of the pixels of confidence 0 (as a
// pair's refinement): confident pixels keep their value.
void fill_unconfident(const Image& view, const cv::Mat& guide, std::vector<float>& s,
                      const std::vector<float>& confidence, const DisparityOptions& o) {
  const int w = view.width, h = view.height;
  cv::Mat c(h, w, CV_32F, const_cast<float*>(confidence.data())), cs(h, w, CV_32F, 0.0f), num, den;
  for (int i = 0; i < w * h; ++i)
    if (confidence[size_t(i)] > 0.0f) cs.at<float>(i) = confidence[size_t(i)] * s[size_t(i)];
  cv::ximgproc::fastGlobalSmootherFilter(guide, cs, num, o.smooth_lambda, o.smooth_sigma_color);
  cv::ximgproc::fastGlobalSmootherFilter(guide, c, den, o.smooth_lambda, o.smooth_sigma_color);
  for (int i = 0; i < w * h; ++i) {
    if (confidence[size_t(i)] > 0.0f || !(view.rgba[size_t(i) * 4 + 3] > 0.0f)) continue;
    const float d = den.at<float>(i);
    if (d > 1e-12f) s[size_t(i)] = num.at<float>(i) / d;
    // else: a pixel no confident estimate reaches keeps its (unchecked) value
    // or NaN
  }
}

cv::Mat guide_of(const Image& view) {
  const GrayImage g = gray_from_image(view);
  cv::Mat guide;
  cv::Mat(view.height, view.width, CV_32F, const_cast<float*>(g.values.data())).convertTo(guide, CV_8U, 255.0);
  return guide;
}

void check_views(const Rectification& r, const std::array<Image, 3>& rectified, const TriangleDepthOptions& o) {
  for (int k = 0; k < 3; ++k)
    if (rectified[k].width != r.width || rectified[k].height != r.height ||
        rectified[k].rgba.size() != size_t(r.width) * size_t(r.height) * 4)
      throw InputError("", "rectified view " + std::to_string(k),
                       "is " + std::to_string(rectified[k].width) + "x" + std::to_string(rectified[k].height) +
                           "; expected the rectification's " + std::to_string(r.width) + "x" +
                           std::to_string(r.height));
  if (o.max_disparities < 16) throw InputError("", "max_disparities", "is less than 16; expected at least 16");
}

// The depths the object can have: its centre's, plus and minus its radius.
struct DepthRange {
  double z_min = 0.0, z_max = 0.0;
};

DepthRange depth_range(const Rectification& r, double object_radius) {
  const double z_center = r.depth(glm::dvec3(0.0));
  return {std::max(z_center - object_radius, 0.05 * z_center), z_center + object_radius};
}

// One pair's matching set-up: both views turned so the baseline is horizontal and scaled, and
// the canvas they are warped onto.
struct PairFrame {
  int i = 0, j = 0;
  double length = 0.0, scale = 1.0, shift = 0.0;
  DisparityOptions matching;
  Affine left, right;
  int width = 0, height = 0;
};

PairFrame pair_frame(const Rectification& r, const std::array<Image, 3>& rectified, const TriangleDepthOptions& o,
                     const DepthRange& range, int p) {
  PairFrame f;
  f.i = kPairs[p][0], f.j = kPairs[p][1];
  const glm::dvec2 b = baseline(r, f.i, f.j);
  f.length = glm::length(b);
  const glm::dvec2 u = b / f.length;
  const double full_range = f.length * (1.0 / range.z_min - 1.0 / range.z_max);
  f.scale = std::min(1.0, o.max_disparities / std::max(full_range, 1.0));
  f.shift = f.scale * f.length / range.z_max;
  f.matching = o.matching;
  f.matching.min_disparity = 0;
  f.matching.num_disparities = int(std::ceil(f.scale * full_range)) + 2;
  const int pad = f.matching.block_size + 4, side_pad = (f.matching.num_disparities + 15) / 16 * 16 + pad;

  f.left.m = f.right.m = f.scale * glm::transpose(glm::dmat2(-u.x, -u.y, u.y,
                                                             -u.x));  // rows (-ux, -uy), (uy, -ux)
  f.right.t = {f.shift, 0.0};
  // The canvas: the two views' object boxes, mapped, with room for the search on both sides
  // (SGBM gives nothing in the reference's first num_disparities columns, and the right view is
  // the reference of the mirrored pair).
  glm::dvec2 lo(1e300), hi(-1e300);
  for (const auto& [view, a] : {std::pair{f.i, f.left}, std::pair{f.j, f.right}}) {
    const Image& img = rectified[view];
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x)
        if (alpha_at(img, x, y) > 0.0f) {
          const glm::dvec2 q = a(glm::dvec2(x, y));
          lo = glm::min(lo, q), hi = glm::max(hi, q);
        }
  }
  if (!(hi.x >= lo.x)) lo = hi = glm::dvec2(0.0);  // no object at all: a tiny empty canvas
  const glm::dvec2 t(side_pad - lo.x, pad - lo.y);
  f.left.t += t, f.right.t += t;
  f.width = int(std::ceil(hi.x - lo.x)) + 2 * side_pad, f.height = int(std::ceil(hi.y - lo.y)) + 2 * pad;
  return f;
}

// Per view, its estimates from its two pairs, with the pair's baseline length.
using ViewEstimates = std::array<std::vector<std::pair<Estimate, double>>, 3>;

ViewEstimates match_pairs(const Rectification& r, const std::array<Image, 3>& rectified, const TriangleDepthOptions& o,
                          const DepthRange& range, TriangleDepthStats& stats, double& longest) {
  ViewEstimates estimates;
  longest = 0.0;
  for (int p = 0; p < 3; ++p) {
    const PairFrame f = pair_frame(r, rectified, o, range, p);
    longest = std::max(longest, f.length);
    const WarpedView a = warp_view(rectified[f.i], f.left, f.width, f.height, f.scale);
    const WarpedView c = warp_view(rectified[f.j], f.right, f.width, f.height, f.scale);
    const PairDisparity d = compute_pair_disparity(a.grey, c.grey, f.matching, a.mask, c.mask, true);
    const double to_s = 1.0 / (f.scale * f.length);
    estimates[f.i].push_back({sample_back(d.left, f.left, rectified[f.i], to_s, f.shift), f.length});
    estimates[f.j].push_back({sample_back(d.right, f.right, rectified[f.j], to_s, f.shift), f.length});
    stats.pairs[p] = {{f.i, f.j},
                      f.scale,
                      f.width,
                      f.height,
                      0,
                      f.matching.num_disparities,
                      int(d.left.anchors.size() + d.right.anchors.size())};
  }
  return estimates;
}

// Each view's inverse depths and which of them are checked.
struct ViewDepths {
  std::array<std::vector<float>, 3> s;
  std::array<std::vector<std::uint8_t>, 3> checked;
};

// Fuses each view's two estimates: agreeing checked ones averaged by baseline, a lone checked
// one taken, unchecked ones averaged.
ViewDepths fuse_estimates(const Rectification& r, const std::array<Image, 3>& rectified, const ViewEstimates& estimates,
                          double tolerance, TriangleDepthStats& stats) {
  const size_t n = size_t(r.width) * size_t(r.height);
  ViewDepths v;
  for (int k = 0; k < 3; ++k) {
    v.s[k].assign(n, kNaN);
    v.checked[k].assign(n, 0);
    const auto& [e1, l1] = estimates[k][0];
    const auto& [e2, l2] = estimates[k][1];
    for (size_t i = 0; i < n; ++i) {
      if (!(rectified[k].rgba[i * 4 + 3] > 0.0f)) continue;
      ++stats.pixels[k];
      const bool c1 = e1.checked[i] && std::isfinite(e1.s[i]), c2 = e2.checked[i] && std::isfinite(e2.s[i]);
      if (c1 && c2 && std::abs(e1.s[i] - e2.s[i]) <= tolerance)
        v.s[k][i] = float((l1 * e1.s[i] + l2 * e2.s[i]) / (l1 + l2)), v.checked[k][i] = 1;
      else if (c1 != c2)
        v.s[k][i] = c1 ? e1.s[i] : e2.s[i], v.checked[k][i] = 1;
      else if (std::isfinite(e1.s[i]) && std::isfinite(e2.s[i]))
        v.s[k][i] = 0.5f * (e1.s[i] + e2.s[i]);
      else
        v.s[k][i] = std::isfinite(e1.s[i]) ? e1.s[i] : e2.s[i];
    }
  }
  return v;
}

// Whether the pixel (qx, qy) of `view` is within a pixel of its mask.
bool near_mask(const Image& view, int qx, int qy) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int sx = qx + dx, sy = qy + dy;
      if (sx >= 0 && sy >= 0 && sx < view.width && sy < view.height && alpha_at(view, sx, sy) > 0.5f) return true;
    }
  return false;
}

// Cross-view check: a checked pixel must land inside each partner's mask (every object point
// projects into every silhouette), and the partner must not see something farther there (it
// would have seen this nearer surface instead; seeing something nearer is an occlusion).
// Returns the checked pixels that pass.
std::array<std::vector<std::uint8_t>, 3> cross_view_check(const Rectification& r, const std::array<Image, 3>& rectified,
                                                          const ViewDepths& v, double tolerance,
                                                          TriangleDepthStats& stats) {
  std::array<std::vector<std::uint8_t>, 3> confirmed = v.checked;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j) {
      if (j == k) continue;
      const glm::dvec2 b = baseline(r, k, j);
      for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x) {
          const size_t i = size_t(y) * size_t(r.width) + size_t(x);
          if (!v.checked[k][i]) continue;
          const glm::dvec2 q = glm::dvec2(x, y) + b * double(v.s[k][i]);
          const int qx = int(std::lround(q.x)), qy = int(std::lround(q.y));
          bool ok = qx >= 0 && qy >= 0 && qx < r.width && qy < r.height;
          if (ok) {
            const size_t o2 = size_t(qy) * size_t(r.width) + size_t(qx);
            ok = near_mask(rectified[j], qx, qy) &&
                 !(std::isfinite(v.s[j][o2]) && v.checked[j][o2] && v.s[j][o2] < v.s[k][i] - tolerance);
          }
          if (!ok && confirmed[k][i]) confirmed[k][i] = 0, ++stats.rejected[k];
        }
    }
  return confirmed;
}

// Anchors, matched across the three views: they reject confirmed pixels of their grey level
// nearby that disagree with them, then take their place with a high confidence (held fixed: the
// fill keeps confident pixels).
void apply_anchors(const Rectification& r, const std::array<cv::Mat, 3>& guides, const std::array<cv::Mat, 3>& masks,
                   const DepthRange& range, const DisparityOptions& m, double longest,
                   std::array<std::vector<float>, 3>& s, std::array<std::vector<float>, 3>& confidence,
                   TriangleDepthStats& stats) {
  const std::vector<TriangleAnchor> anchors =
      match_triangle_anchors(r, guides, masks, 1.0 / range.z_max, 1.0 / range.z_min, m);
  const double reject = m.anchor_reject / longest;  // in s
  for (const TriangleAnchor& a : anchors) {
    const int grey = guides[a.view].at<std::uint8_t>(a.y, a.x);
    for (int y = std::max(0, a.y - m.anchor_radius); y <= std::min(r.height - 1, a.y + m.anchor_radius); ++y)
      for (int x = std::max(0, a.x - m.anchor_radius); x <= std::min(r.width - 1, a.x + m.anchor_radius); ++x) {
        const size_t i = size_t(y) * size_t(r.width) + size_t(x);
        if (confidence[a.view][i] == 1.0f &&
            std::abs(guides[a.view].at<std::uint8_t>(y, x) - grey) < 255.0f * m.anchor_color &&
            std::abs(s[a.view][i] - a.s) > reject)
          confidence[a.view][i] = 0.0f, ++stats.rejected_by_anchors[a.view];
      }
  }
  for (const TriangleAnchor& a : anchors) {
    const size_t i = size_t(a.y) * size_t(r.width) + size_t(a.x);
    s[a.view][i] = a.s;
    confidence[a.view][i] = m.anchor_weight;
    ++stats.anchors[a.view];
  }
}

}  // namespace

std::array<std::vector<float>, 3> triangle_inverse_depth(const Rectification& r, const std::array<Image, 3>& rectified,
                                                         const TriangleDepthOptions& o, TriangleDepthStats* stats_out) {
  check_views(r, rectified, o);
  TriangleDepthStats stats;
  stats.object_radius = o.radius_margin * estimate_object_radius(r, rectified);
  const DepthRange range = depth_range(r, stats.object_radius);
  double longest = 0.0;
  const ViewEstimates estimates = match_pairs(r, rectified, o, range, stats, longest);
  const double tolerance = o.consistency_tolerance / longest;  // in s
  ViewDepths v = fuse_estimates(r, rectified, estimates, tolerance, stats);
  const std::array<std::vector<std::uint8_t>, 3> confirmed = cross_view_check(r, rectified, v, tolerance, stats);

  const size_t n = size_t(r.width) * size_t(r.height);
  std::array<cv::Mat, 3> guides, masks;
  std::array<std::vector<float>, 3> confidence;
  for (int k = 0; k < 3; ++k) {
    guides[k] = guide_of(rectified[k]);
    masks[k] = cv::Mat(r.height, r.width, CV_8U, cv::Scalar(0));
    for (size_t i = 0; i < n; ++i) masks[k].at<std::uint8_t>(int(i)) = rectified[k].rgba[i * 4 + 3] > 0.5f;
    confidence[k].assign(n, 0.0f);
    for (size_t i = 0; i < n; ++i) confidence[k][i] = confirmed[k][i] ? 1.0f : 0.0f;
  }
  const DisparityOptions& m = o.matching;
  if (m.anchors) apply_anchors(r, guides, masks, range, m, longest, v.s, confidence, stats);
  for (int k = 0; k < 3; ++k) {
    for (size_t i = 0; i < n; ++i) stats.checked[k] += confidence[k][i] > 0.0f;
    fill_unconfident(rectified[k], guides[k], v.s[k], confidence[k], m);
  }
  if (stats_out) *stats_out = stats;
  return v.s;
}

}  // namespace pv
