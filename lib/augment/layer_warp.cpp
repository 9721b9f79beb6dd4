#include "augment/layer_warp.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace pv {
namespace {

cv::Matx33d to_cv(const glm::dmat3& m) {
  cv::Matx33d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = m[c][r];
  return out;
}

// How many view pixels one source pixel spans near the source's center (the smaller axis).
double magnification(const glm::dmat3& h, const glm::dvec2& at) {
  auto map = [&](const glm::dvec2& p) {
    const glm::dvec3 q = h * glm::dvec3(p, 1.0);
    return glm::dvec2(q) / q.z;
  };
  const glm::dvec2 c = map(at);
  return std::min(glm::length(map(at + glm::dvec2(1.0, 0.0)) - c), glm::length(map(at + glm::dvec2(0.0, 1.0)) - c));
}

}  // namespace

WarpedLayer warp_layer(const Image& source, const glm::dmat3& homography, int view_width, int view_height,
                       double blur_sigma) {
  WarpedLayer out;
  if (source.width < 2 || source.height < 2) return out;
  double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
  for (const glm::dvec2 corner :
       {glm::dvec2(-0.5, -0.5), glm::dvec2(source.width - 0.5, -0.5), glm::dvec2(-0.5, source.height - 0.5),
        glm::dvec2(source.width - 0.5, source.height - 0.5)}) {
    const glm::dvec3 q = homography * glm::dvec3(corner, 1.0);
    if (!(q.z > 0.0)) return out;
    lo_x = std::min(lo_x, q.x / q.z), hi_x = std::max(hi_x, q.x / q.z);
    lo_y = std::min(lo_y, q.y / q.z), hi_y = std::max(hi_y, q.y / q.z);
  }
  const int x0 = std::max(0, static_cast<int>(std::floor(lo_x))), y0 = std::max(0, static_cast<int>(std::floor(lo_y)));
  const int x1 = std::min(view_width, static_cast<int>(std::ceil(hi_x)) + 1);
  const int y1 = std::min(view_height, static_cast<int>(std::ceil(hi_y)) + 1);
  if (x1 <= x0 || y1 <= y0) return out;

  cv::Mat image(source.height, source.width, CV_32FC4, const_cast<float*>(source.rgba.data()));
  glm::dmat3 h = homography;
  const double m = magnification(homography, glm::dvec2(0.5 * (source.width - 1), 0.5 * (source.height - 1)));
  cv::Mat reduced;
  if (m < 0.75) {  // reduce by area to about one source pixel per view pixel, then warp
    const int w = std::max(2, static_cast<int>(std::lround(source.width * m))),
              hgt = std::max(2, static_cast<int>(std::lround(source.height * m)));
    cv::resize(image, reduced, cv::Size(w, hgt), 0, 0, cv::INTER_AREA);
    const double sx = static_cast<double>(source.width) / w, sy = static_cast<double>(source.height) / hgt;
    // Reduced pixel (x, y) covers source pixels around (x + 0.5) s - 0.5.
    const glm::dmat3 up(glm::dvec3(sx, 0.0, 0.0), glm::dvec3(0.0, sy, 0.0),
                        glm::dvec3(0.5 * sx - 0.5, 0.5 * sy - 0.5, 1.0));
    h = homography * up;
    blur_sigma *= static_cast<double>(w) / source.width;
    image = reduced;
  }
  if (blur_sigma > 0.0) {
    cv::Mat blurred;
    cv::GaussianBlur(image, blurred, cv::Size(0, 0), blur_sigma, blur_sigma, cv::BORDER_CONSTANT);
    image = blurred;
  }
  const glm::dmat3 shift(glm::dvec3(1.0, 0.0, 0.0), glm::dvec3(0.0, 1.0, 0.0), glm::dvec3(-x0, -y0, 1.0));
  out.x0 = x0, out.y0 = y0, out.width = x1 - x0, out.height = y1 - y0;
  out.rgba.assign(static_cast<size_t>(out.width) * out.height * 4, 0.0f);
  cv::Mat target(out.height, out.width, CV_32FC4, out.rgba.data());
  cv::warpPerspective(image, target, to_cv(shift * h), target.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                      cv::Scalar::all(0));
  return out;
}

void composite_over(Image& view, const WarpedLayer& layer) {
  for (int y = 0; y < layer.height; ++y)
    for (int x = 0; x < layer.width; ++x) {
      const float* l = &layer.rgba[(static_cast<size_t>(y) * layer.width + x) * 4];
      if (l[3] <= 0.0f) continue;
      float* v = &view.rgba[(static_cast<size_t>(y + layer.y0) * view.width + x + layer.x0) * 4];
      const float keep = 1.0f - std::min(l[3], 1.0f);
      for (int k = 0; k < 4; ++k) v[k] = l[k] + keep * v[k];
    }
}

void darken(Image& view, const WarpedLayer& layer, double opacity) {
  for (int y = 0; y < layer.height; ++y)
    for (int x = 0; x < layer.width; ++x) {
      const float a = layer.rgba[(static_cast<size_t>(y) * layer.width + x) * 4 + 3];
      if (a <= 0.0f) continue;
      float* v = &view.rgba[(static_cast<size_t>(y + layer.y0) * view.width + x + layer.x0) * 4];
      const float keep = 1.0f - static_cast<float>(opacity) * std::min(a, 1.0f);
      for (int k = 0; k < 3; ++k) v[k] *= keep;
    }
}

}  // namespace pv
