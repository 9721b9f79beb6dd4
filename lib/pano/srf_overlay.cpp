#include "pano/srf_overlay.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "image/srgb.h"

namespace pv {
namespace {

constexpr int kShift = 4;  // OpenCV's fractional bits: vertices placed to 1/16 pixel

cv::Mat to_srgb8(const Image& view) {
  cv::Mat out(view.height, view.width, CV_8UC3);
  for (int y = 0; y < view.height; ++y)
    for (int x = 0; x < view.width; ++x) {
      const float* p = &view.rgba[(static_cast<size_t>(y) * view.width + x) * 4];
      cv::Vec3b& q = out.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c)  // premultiplied = over black; BGR order
        q[2 - c] = static_cast<uchar>(std::lround(255.0f * linear_to_srgb(std::clamp(p[c], 0.0f, 1.0f))));
    }
  return out;
}

Image to_linear(const cv::Mat& bgr) {
  std::array<float, 256> decode{};
  for (int k = 0; k < 256; ++k) decode[k] = srgb_to_linear(k / 255.0f);
  Image out;
  out.width = bgr.cols;
  out.height = bgr.rows;
  out.rgba.resize(static_cast<size_t>(out.width) * out.height * 4);
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b q = bgr.at<cv::Vec3b>(y, x);
      float* p = &out.rgba[(static_cast<size_t>(y) * out.width + x) * 4];
      for (int c = 0; c < 3; ++c) p[c] = decode[q[2 - c]];
      p[3] = 1.0f;
    }
  return out;
}

cv::Point fixed_point(const glm::dvec2& p) {
  const double s = 1 << kShift, limit = 1e6;
  return {static_cast<int>(std::lround(std::clamp(p.x, -limit, limit) * s)),
          static_cast<int>(std::lround(std::clamp(p.y, -limit, limit) * s))};
}

// A PRF polygon in view pixels, clipped to the part in front of the camera (z >= near).
std::vector<cv::Point> project_polygon(const PinholeCamera& camera, const std::vector<glm::dvec3>& polygon) {
  const double near = 1e-3 * kSrfOriginDistance;
  std::vector<glm::dvec3> cam, clipped;
  for (const glm::dvec3& p : polygon) cam.push_back(camera.R * p);
  for (size_t i = 0; i < cam.size(); ++i) {  // Sutherland-Hodgman against one plane
    const glm::dvec3 a = cam[i], b = cam[(i + 1) % cam.size()];
    if (a.z >= near) clipped.push_back(a);
    if ((a.z >= near) != (b.z >= near)) clipped.push_back(glm::mix(a, b, (near - a.z) / (b.z - a.z)));
  }
  std::vector<cv::Point> out;
  for (const glm::dvec3& q : clipped) {
    const glm::dvec3 h = camera.K * q;
    out.push_back(fixed_point({h.x / h.z, h.y / h.z}));
  }
  return out;
}

struct Face {
  std::vector<glm::dvec3> corners;
  cv::Scalar color;  // BGR
  double depth = 0.0;
};

}  // namespace

Image draw_srf_overlay(const Image& view, const PinholeCamera& camera, const SrfSolution& s, const SrfClicks& clicks) {
  cv::Mat image = to_srgb8(view);
  const glm::dvec3 o = s.origin, x = s.ends[0], y = s.ends[1], z = s.ends[2];
  std::vector<Face> faces = {{{o, x, x + y - o, y}, cv::Scalar(40, 150, 255)},   // x-y: the plane objects stand on
                             {{o, x, x + z - o, z}, cv::Scalar(230, 160, 70)},   // x-z
                             {{o, y, y + z - o, z}, cv::Scalar(200, 120, 40)}};  // y-z
  for (Face& f : faces) f.depth = (camera.R * (0.25 * (f.corners[0] + f.corners[1] + f.corners[2] + f.corners[3]))).z;
  // Far to near, each over what is behind it; but the x-y face last, so its colour stays its own.
  std::sort(faces.begin() + 1, faces.end(), [](const Face& a, const Face& b) { return a.depth > b.depth; });
  std::rotate(faces.begin(), faces.begin() + 1, faces.end());
  for (const Face& f : faces) {
    const std::vector<cv::Point> polygon = project_polygon(camera, f.corners);
    if (polygon.size() < 3) continue;
    cv::Mat layer = image.clone();
    cv::fillConvexPoly(layer, polygon, f.color, cv::LINE_AA, kShift);
    cv::addWeighted(layer, 0.45, image, 0.55, 0.0, image);
  }
  for (const Face& f : faces) {
    const std::vector<cv::Point> polygon = project_polygon(camera, f.corners);
    if (polygon.size() >= 2) cv::polylines(image, polygon, true, cv::Scalar(255, 255, 255), 1, cv::LINE_AA, kShift);
  }
  const glm::dvec2 clicked[3] = {clicks.x, clicks.y, clicks.z};
  const cv::Scalar axis_colors[3] = {cv::Scalar(40, 40, 230), cv::Scalar(40, 200, 40), cv::Scalar(230, 80, 30)};
  const char* labels[4] = {"O", "X", "Y", "Z"};
  for (int k = 0; k < 3; ++k)
    cv::line(image, fixed_point(clicks.o), fixed_point(clicked[k]), axis_colors[k], 2, cv::LINE_AA, kShift);
  const glm::dvec2 points[4] = {clicks.o, clicks.x, clicks.y, clicks.z};
  for (int k = 0; k < 4; ++k) {
    cv::circle(image, fixed_point(points[k]), 3 << kShift, cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA, kShift);
    const cv::Point at(static_cast<int>(points[k].x) + 5, static_cast<int>(points[k].y) - 5);
    cv::putText(image, labels[k], at, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(image, labels[k], at, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  const std::string caption = s.right_handed ? "right-handed" : "left-handed";
  cv::putText(image, caption, cv::Point(8, 20), cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(image, caption, cv::Point(8, 20), cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(255, 255, 255), 1,
              cv::LINE_AA);
  return to_linear(image);
}

}  // namespace pv
