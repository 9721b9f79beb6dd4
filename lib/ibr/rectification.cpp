// Rectification of three views (eq. 3): R_r from the triangle of camera centers, H_i, warps.
#include "ibr/rectification.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "ibr/view_geometry.h"
#include "image/image_read.h"

namespace pv {
namespace {

// R_r for the labelling C1 = a, C2 = b (c the third): rows x, y, z.
glm::dmat3 rectified_rotation(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  glm::dvec3 z = glm::normalize(glm::cross(b - a, c - a));
  if (glm::dot(z, a) > 0.0) z = -z;  // towards the object (the origin), as the views look
  const glm::dvec3 x = glm::normalize(b - a);
  const glm::dvec3 y = glm::cross(z, x);
  return glm::transpose(glm::dmat3(x, y, z));
}

double trace(const glm::dmat3& m) { return m[0][0] + m[1][1] + m[2][2]; }

// eq. 3: H_i = K R_r R_i^-1 K_i^-1 (R_i^-1 = R_i^T), for r.K as it stands.
void set_homographies(const ObjectMovie& om, Rectification& r) {
  for (int k = 0; k < 3; ++k) {
    const OmView& v = om.views[r.views[k]];
    r.homographies[k] = r.K * r.rotation * glm::transpose(camera_rotation(v.pan, v.tilt)) *
                        glm::inverse(intrinsic_matrix(v.intrinsics));
  }
}

// The principal point and canvas that hold the three warped images whole: the bounding box of
// their warped corners, at most kMaxCanvas times the first view's size per side (then centered
// on the object's center as the centroid of the three centers sees it).
void fit_canvas(const ObjectMovie& om, Rectification& r) {
  constexpr double kMaxCanvas = 4.0;
  set_homographies(om, r);  // with the principal point at 0
  glm::dvec2 lo(1e300), hi(-1e300);
  for (int k = 0; k < 3; ++k) {
    const Intrinsics& in = om.views[r.views[k]].intrinsics;
    for (const glm::dvec2 corner : {glm::dvec2(-0.5, -0.5), glm::dvec2(in.width - 0.5, -0.5),
                                    glm::dvec2(-0.5, in.height - 0.5), glm::dvec2(in.width - 0.5, in.height - 0.5)}) {
      const glm::dvec3 q = r.homographies[k] * glm::dvec3(corner, 1.0);
      if (!(q.z > 0.0)) continue;  // behind the rectified camera: the size cap below decides
      lo = glm::min(lo, glm::dvec2(q) / q.z);
      hi = glm::max(hi, glm::dvec2(q) / q.z);
    }
  }
  const Intrinsics& first = om.views[r.views[0]].intrinsics;
  const glm::dvec2 limit = kMaxCanvas * glm::dvec2(first.width, first.height);
  const glm::dvec3 centroid = (r.centers[0] + r.centers[1] + r.centers[2]) / 3.0;
  const glm::dvec3 origin = r.rotation * -centroid;
  const glm::dvec2 center(r.K[0][0] * origin.x / origin.z, r.K[1][1] * origin.y / origin.z);
  for (int a = 0; a < 2; ++a) {
    if (!(hi[a] - lo[a] <= limit[a])) lo[a] = center[a] - 0.5 * limit[a], hi[a] = center[a] + 0.5 * limit[a];
    const int size = static_cast<int>(std::ceil(hi[a] - lo[a] - 1e-9));
    r.K[2][a] = -0.5 - lo[a];  // the box's low edge at pixel -0.5 (pixel 0's centre at 0)
    (a == 0 ? r.width : r.height) = std::max(size, 1);
  }
}

}  // namespace

Rectification rectify_triangle(const ObjectMovie& om, const ViewTriangle& triangle) {
  std::array<glm::dmat3, 3> R;
  std::array<glm::dvec3, 3> C;
  for (int k = 0; k < 3; ++k) {
    const OmView& v = om.views[triangle.views[k]];
    R[k] = camera_rotation(v.pan, v.tilt);
    C[k] = camera_center(om, v);
  }
  // The labelling (a, b, c) whose R_r turns the views least.
  static constexpr int kOrders[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {1, 0, 2}, {2, 1, 0}, {0, 2, 1}};
  Rectification r;
  double best = -1e300;
  for (const auto& order : kOrders) {
    const glm::dmat3 candidate = rectified_rotation(C[order[0]], C[order[1]], C[order[2]]);
    double score = 0.0;
    for (int k = 0; k < 3; ++k) score += trace(candidate * glm::transpose(R[k]));
    if (score <= best) continue;
    best = score;
    r.rotation = candidate;
    for (int k = 0; k < 3; ++k)
      r.views[k] = triangle.views[order[k]], r.centers[k] = C[order[k]], r.view_rotations[k] = R[order[k]];
  }
  const Intrinsics& first = om.views[r.views[0]].intrinsics;
  r.K = intrinsic_matrix(first);
  r.K[2][0] = r.K[2][1] = 0.0;
  fit_canvas(om, r);
  set_homographies(om, r);
  return r;
}

glm::dvec2 rectified_pixel(const Rectification& r, int k, const glm::dvec3& point) {
  return project_to_pixels(r.K, r.rotation, r.centers[k], point);
}

Image warp_image(const Image& image, const glm::dmat3& homography, int width, int height) {
  cv::Mat source(image.height, image.width, CV_32FC4, const_cast<float*>(image.rgba.data()));
  cv::Mat H(3, 3, CV_64F);
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) H.at<double>(row, col) = homography[col][row];  // glm: [column][row]
  Image out;
  out.width = width;
  out.height = height;
  out.rgba.assign(static_cast<size_t>(width) * height * 4, 0.0f);
  cv::Mat target(height, width, CV_32FC4, out.rgba.data());
  cv::warpPerspective(source, target, H, target.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return out;
}

std::array<Image, 3> rectify_images(const ObjectMovie& om, const Rectification& r) {
  std::array<Image, 3> out;
  for (int k = 0; k < 3; ++k)
    out[k] = warp_image(read_image(om.folder / om.views[r.views[k]].image), r.homographies[k], r.width, r.height);
  return out;
}

}  // namespace pv
