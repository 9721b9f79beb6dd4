// SSIM of two views inside the union of their masks (see view_ssim.h).
#include "eval/view_ssim.h"

#include <algorithm>
#include <string>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "image/srgb.h"

namespace pv {
namespace {

cv::Mat encoded_luma(const Image& image) {
  cv::Mat out(image.height, image.width, CV_32F);
  for (int i = 0; i < int(out.total()); ++i) {
    const float* p = &image.rgba[size_t(i) * 4];
    auto e = [](float v) { return linear_to_srgb(std::clamp(v, 0.0f, 1.0f)); };
    out.at<float>(i) = 0.299f * e(p[0]) + 0.587f * e(p[1]) + 0.114f * e(p[2]);
  }
  return out;
}

}  // namespace

double view_ssim(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height || a.rgba.size() != b.rgba.size())
    throw InputError("", "views",
                     "are " + std::to_string(a.width) + "x" + std::to_string(a.height) + " and " +
                         std::to_string(b.width) + "x" + std::to_string(b.height) + "; expected one size");
  const cv::Mat x = encoded_luma(a), y = encoded_luma(b);
  auto blur = [](const cv::Mat& m) {
    cv::Mat out;
    cv::GaussianBlur(m, out, cv::Size(11, 11), 1.5);
    return out;
  };
  const cv::Mat mx = blur(x), my = blur(y);
  const cv::Mat sxx = blur(x.mul(x)) - mx.mul(mx), syy = blur(y.mul(y)) - my.mul(my), sxy = blur(x.mul(y)) - mx.mul(my);
  constexpr double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
  double sum = 0.0;
  long long pixels = 0;
  for (int i = 0; i < int(x.total()); ++i) {
    if (!(a.rgba[size_t(i) * 4 + 3] > 0.0f) && !(b.rgba[size_t(i) * 4 + 3] > 0.0f)) continue;
    const double ux = mx.at<float>(i), uy = my.at<float>(i);
    sum += ((2 * ux * uy + c1) * (2 * sxy.at<float>(i) + c2)) /
           ((ux * ux + uy * uy + c1) * (sxx.at<float>(i) + syy.at<float>(i) + c2));
    ++pixels;
  }
  return pixels ? sum / double(pixels) : 1.0;
}

}  // namespace pv
