// Ground-truth inverse depth of rectified views: back-project the rendered depth, re-measure it
// along the rectified axis, warp the Z map with the view's homography.
#include "eval/true_depth.h"

#include <cmath>
#include <limits>
#include <string>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "ibr/view_geometry.h"

namespace pv {

std::vector<float> true_inverse_depth(const ObjectMovie& om, const Rectification& r, int k, const Image& view) {
  const OmView& v = om.views.at(static_cast<size_t>(r.views[k]));
  const Intrinsics& in = v.intrinsics;
  const size_t pixels = size_t(in.width) * in.height;
  if (view.width != in.width || view.height != in.height || view.rgba.size() != pixels * 4 ||
      view.depth.size() != pixels)
    throw InputError(v.image, "depth",
                     "is missing or not " + std::to_string(in.width) + "x" + std::to_string(in.height) +
                         "; expected the view rendered with its depth");
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  // A camera point is d K_i^-1 (x, y, 1); its rectified Z is d times the third row of
  // R_r R_i^T K_i^-1 at the pixel (the centers all lie in the plane Z = 0 of every rectified view).
  const glm::dmat3 to_rectified = r.rotation * glm::transpose(r.view_rotations[k]) * glm::inverse(intrinsic_matrix(in));
  const glm::dvec3 row(to_rectified[0][2], to_rectified[1][2], to_rectified[2][2]);
  cv::Mat Z(in.height, in.width, CV_32F, cv::Scalar(kNaN));
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      const size_t i = size_t(y) * in.width + x;
      const float d = view.depth[i];
      if (!(view.rgba[i * 4 + 3] > 0.0f) || !std::isfinite(d)) continue;
      Z.at<float>(y, x) = static_cast<float>(d * glm::dot(row, glm::dvec3(x, y, 1.0)));
    }
  cv::Mat H(3, 3, CV_64F);
  for (int row_index = 0; row_index < 3; ++row_index)
    for (int col = 0; col < 3; ++col)
      H.at<double>(row_index, col) = r.homographies[k][col][row_index];  // glm: [column][row]
  std::vector<float> s(size_t(r.width) * r.height, kNaN);
  cv::Mat warped(r.height, r.width, CV_32F, s.data());
  cv::warpPerspective(Z, warped, H, warped.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar(kNaN));
  for (float& value : s) value = value > 0.0f ? 1.0f / value : kNaN;
  return s;
}

PreparedTriangle prepare_true_triangle(const ObjectMovie& om, const ViewTriangulation& t, int triangle,
                                       const std::vector<Image>& views) {
  PreparedTriangle p;
  p.triangle = triangle;
  p.rectification = rectify_triangle(om, t.triangles.at(static_cast<size_t>(triangle)));
  const Rectification& r = p.rectification;
  for (int k = 0; k < 3; ++k) {
    const Image& view = views.at(static_cast<size_t>(r.views[k]));
    p.originals[k] = view;
    p.originals[k].depth.clear();  // as read_image gives a PNG view
    p.rectified[k] = warp_image(view, r.homographies[k], r.width, r.height);
    p.inverse_depth[k] = true_inverse_depth(om, r, k, view);
  }
  return p;
}

}  // namespace pv
