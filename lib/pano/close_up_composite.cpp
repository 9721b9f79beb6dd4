// The close-up faded in over a rendered view (the paper's textured plate at (pan_n, tilt_n, f_n) in
// front of the panorama): output pixel -> ray -> close-up pixel is the homography G = K_n R_n R^T K^-1,
// resampled by cv::warpPerspective on the box the close-up covers, then composited "over".
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "pano/close_up.h"

namespace pv {
namespace {

// The output pixels to warp: the bounding box of the close-up's corners (pixel edges) projected into
// the output, a pixel wider for the bilinear edge; the whole frame when a corner is behind the output
// camera (then the close-up's region is unbounded in the image plane). With all four corners in front,
// a pixel whose ray is behind the close-up camera cannot map into it (that ray's opposite would be in the
// close-up's frustum, so in front of the output camera), so only the box needs warping.
cv::Rect covered_box(const PinholeCamera& camera, const PinholeCamera& close_up, bool& all_in_front) {
  const double w = close_up.width, h = close_up.height;
  const glm::dvec2 corners[4] = {{-0.5, -0.5}, {w - 0.5, -0.5}, {w - 0.5, h - 0.5}, {-0.5, h - 0.5}};
  glm::dvec2 lo(1e300), hi(-1e300);
  all_in_front = true;
  for (const glm::dvec2& corner : corners) {
    const std::optional<glm::dvec2> p = pixel_of_direction(camera, ray_of_pixel(close_up, corner));
    if (!p) {
      all_in_front = false;
      return {0, 0, camera.width, camera.height};
    }
    lo = glm::min(lo, *p);
    hi = glm::max(hi, *p);
  }
  const double x0 = std::max(0.0, std::floor(lo.x) - 1.0), y0 = std::max(0.0, std::floor(lo.y) - 1.0);
  const double x1 = std::min<double>(camera.width, std::ceil(hi.x) + 2.0);
  const double y1 = std::min<double>(camera.height, std::ceil(hi.y) + 2.0);
  if (x1 <= x0 || y1 <= y0) return {};
  return {static_cast<int>(x0), static_cast<int>(y0), static_cast<int>(x1 - x0), static_cast<int>(y1 - y0)};
}

}  // namespace

void composite_close_up(Image& image, const PinholeCamera& camera, const CloseUp& close_up,
                        const DewarpedView& close_up_view, double alpha) {
  if (!(alpha > 0.0)) return;
  const float a = static_cast<float>(std::min(alpha, 1.0));
  const Image& src = close_up.image;
  if (src.width != close_up_view.width || src.height != close_up_view.height ||
      src.rgba.size() != static_cast<size_t>(src.width) * src.height * 4)
    throw InputError(close_up.file, "image",
                     "the close-up image is " + std::to_string(src.width) + "x" + std::to_string(src.height) +
                         ", its view " + std::to_string(close_up_view.width) + "x" +
                         std::to_string(close_up_view.height) + "; expected the same size");
  if (image.width != camera.width || image.height != camera.height ||
      image.rgba.size() != static_cast<size_t>(image.width) * image.height * 4)
    throw InputError("", "image",
                     "the rendered image is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                         ", its camera " + std::to_string(camera.width) + "x" + std::to_string(camera.height) +
                         "; expected the same size");
  const PinholeCamera n = view_camera(close_up_view);
  bool all_in_front = true;
  const cv::Rect box = covered_box(camera, n, all_in_front);
  if (box.empty()) return;

  // Output pixel (x + box.x, y + box.y) -> close-up pixel: G T, with T the box's offset.
  glm::dmat3 g = n.K * n.R * pixel_to_world(camera);
  g = g * glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(box.x, box.y, 1));
  cv::Matx33d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = g[c][r];
  const cv::Mat source(src.height, src.width, CV_32FC4, const_cast<float*>(src.rgba.data()));
  cv::Mat warped;
  cv::warpPerspective(source, warped, m, box.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT,
                      cv::Scalar::all(0.0));

  // "Over", premultiplied: out = a c + (1 - a alpha_c) dst. Rays behind the close-up camera (w <= 0)
  // are skipped; with a corner behind the output camera some may fall in the warped frame.
  for (int y = 0; y < box.height; ++y) {
    const float* s = warped.ptr<float>(y);
    float* d = &image.rgba[(static_cast<size_t>(y + box.y) * image.width + box.x) * 4];
    for (int x = 0; x < box.width; ++x, s += 4, d += 4) {
      if (s[3] == 0.0f && s[0] == 0.0f && s[1] == 0.0f && s[2] == 0.0f) continue;
      if (!all_in_front && !(m(2, 0) * x + m(2, 1) * y + m(2, 2) > 0.0)) continue;
      const float keep = 1.0f - a * s[3];
      for (int k = 0; k < 4; ++k) d[k] = a * s[k] + keep * d[k];
    }
  }
}

}  // namespace pv
