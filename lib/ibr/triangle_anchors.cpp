// Anchors matched across the three views of a rectified triangle (see
// triangle_anchors.h).
#include "ibr/triangle_anchors.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <opencv2/imgproc.hpp>

namespace pv {
namespace {

constexpr int kMaxCorners = 1000;  // per view: the sweep costs ~steps x 2 windows per corner

glm::dvec2 baseline(const Rectification& r, int i, int j) {
  const glm::dvec3 b = r.rotation * (r.centers[i] - r.centers[j]);
  return {r.K[0][0] * b.x, r.K[1][1] * b.y};
}

// A partner view with its integral images, for the window's mean and spread in
// O(1).
struct Partner {
  const cv::Mat* grey = nullptr;
  cv::Mat inside;  // mask eroded by the window: the window lies in the object
  cv::Mat sum, squares;
  glm::dvec2 b{0.0};
};

// NCC of the zero-mean template (t, its norm) with the window of `p` centered
// at (x, y).
float ncc_at(const Partner& p, const std::vector<float>& t, double t_norm, int x, int y, int h) {
  const int n = (2 * h + 1) * (2 * h + 1);
  const int x0 = x - h, y0 = y - h, x1 = x + h + 1, y1 = y + h + 1;
  const double sum =
      p.sum.at<double>(y1, x1) - p.sum.at<double>(y0, x1) - p.sum.at<double>(y1, x0) + p.sum.at<double>(y0, x0);
  const double sq = p.squares.at<double>(y1, x1) - p.squares.at<double>(y0, x1) - p.squares.at<double>(y1, x0) +
                    p.squares.at<double>(y0, x0);
  const double var = sq - sum * sum / n;
  if (var < 1e-6 || t_norm < 1e-6) return -1.0f;
  double cross = 0.0;
  int i = 0;
  for (int yy = y0; yy < y1; ++yy) {
    const std::uint8_t* row = p.grey->ptr<std::uint8_t>(yy);
    for (int xx = x0; xx < x1; ++xx) cross += t[size_t(i++)] * row[xx];
  }
  return float(cross / (t_norm * std::sqrt(var)));
}

// The zero-mean template of the window around (x, y), into t; returns its norm.
double zero_mean_template(const cv::Mat& grey, int x, int y, int h, std::vector<float>& t) {
  double mean = 0.0;
  for (int yy = y - h, i = 0; yy <= y + h; ++yy)
    for (int xx = x - h; xx <= x + h; ++xx) mean += (t[size_t(i++)] = grey.at<std::uint8_t>(yy, xx));
  mean /= double(t.size());
  double norm = 0.0;
  for (float& v : t) v = float(v - mean), norm += double(v) * v;
  return std::sqrt(norm);
}

// The search along inverse depth s = s_min + i step, for one view's partners.
struct AnchorSearch {
  std::array<Partner, 2> partners;
  double s_min = 0.0, step = 0.0;
  int steps = 0, apart = 0, h = 0;
};

// The template's score at each step: the lower NCC of the two partners, -1 where either is
// outside its eroded mask or the image.
void score_steps(const AnchorSearch& a, const std::vector<float>& t, double norm, int x, int y,
                 std::vector<float>& scores) {
  scores.assign(size_t(a.steps), -1.0f);
  for (int i = 0; i < a.steps; ++i) {
    const double s = a.s_min + i * a.step;
    float score = 1.0f;
    for (const Partner& p : a.partners) {
      const int qx = int(std::lround(x + p.b.x * s)), qy = int(std::lround(y + p.b.y * s));
      if (qx < a.h || qy < a.h || qx >= p.grey->cols - a.h || qy >= p.grey->rows - a.h ||
          !p.inside.at<std::uint8_t>(qy, qx)) {
        score = -1.0f;
        break;
      }
      score = std::min(score, ncc_at(p, t, norm, qx, qy, a.h));
    }
    scores[size_t(i)] = score;
  }
}

// The best step, if it is good enough and clear of the second best (at least `apart` steps
// away), refined by a parabola through the peak and its neighbours; nullopt otherwise.
std::optional<std::pair<double, float>> best_step(const AnchorSearch& a, const std::vector<float>& scores,
                                                  const DisparityOptions& o) {
  const int best = int(std::max_element(scores.begin(), scores.end()) - scores.begin());
  float second = -1.0f;
  for (int i = 0; i < a.steps; ++i)
    if (std::abs(i - best) > a.apart) second = std::max(second, scores[size_t(i)]);
  if (scores[size_t(best)] < o.anchor_min_ncc || scores[size_t(best)] - second < o.anchor_margin) return std::nullopt;
  double offset = 0.0;
  if (best > 0 && best + 1 < a.steps) {
    const double l = scores[size_t(best - 1)], b = scores[size_t(best)], d = scores[size_t(best + 1)];
    const double den = l - 2.0 * b + d;
    if (den < 0.0 && l > -1.0f && d > -1.0f) offset = std::clamp(0.5 * (l - d) / den, -0.5, 0.5);
  }
  return std::pair{best + offset, scores[size_t(best)]};
}

}  // namespace

std::vector<TriangleAnchor> match_triangle_anchors(const Rectification& r, const std::array<cv::Mat, 3>& grey,
                                                   const std::array<cv::Mat, 3>& masks, double s_min, double s_max,
                                                   const DisparityOptions& o) {
  const int h = o.anchor_window / 2;
  const cv::Mat window = cv::Mat::ones(o.anchor_window, o.anchor_window, CV_8U);
  std::array<Partner, 3> views;
  for (int k = 0; k < 3; ++k) {
    views[k].grey = &grey[k];
    cv::erode(masks[k] != 0, views[k].inside, window);
    cv::integral(grey[k], views[k].sum, views[k].squares, CV_64F, CV_64F);
  }
  std::vector<TriangleAnchor> anchors;
  std::vector<float> t(size_t(o.anchor_window) * size_t(o.anchor_window)), scores;
  for (int k = 0; k < 3; ++k) {
    AnchorSearch a;
    a.partners = {views[(k + 1) % 3], views[(k + 2) % 3]};
    a.partners[0].b = baseline(r, k, (k + 1) % 3);
    a.partners[1].b = baseline(r, k, (k + 2) % 3);
    const double longest = std::max(glm::length(a.partners[0].b), glm::length(a.partners[1].b));
    a.s_min = s_min;
    a.step = 1.0 / longest;  // a pixel along the longest baseline; the parabola refines
    a.steps = int(std::ceil((s_max - s_min) / a.step)) + 1;
    a.apart = int(std::ceil(2.0 / (a.step * longest)));  // 2 px along the longest baseline
    a.h = h;
    std::vector<cv::Point2f> corners;
    cv::goodFeaturesToTrack(grey[k], corners, std::min(o.max_anchors, kMaxCorners), o.corner_quality, o.corner_distance,
                            views[k].inside, 3);
    for (const cv::Point2f& c : corners) {
      const int x = int(std::lround(c.x)), y = int(std::lround(c.y));
      if (x < h || y < h || x >= grey[k].cols - h || y >= grey[k].rows - h) continue;
      const double norm = zero_mean_template(grey[k], x, y, h, t);
      score_steps(a, t, norm, x, y, scores);
      if (const auto best = best_step(a, scores, o))
        anchors.push_back({k, x, y, float(s_min + best->first * a.step), best->second});
    }
  }
  return anchors;
}

}  // namespace pv
