// Capturing an object movie with the renderer: the manifest loads, the images have the object's
// mask as alpha, and each view's silhouette is where the manifest's camera puts the object.
// Also `polyview om` as users see it: exit codes and located messages.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <opencv2/imgproc.hpp>

#include "ibr/capture_object_movie.h"
#include "ibr/rectification.h"
#include "ibr/view_geometry.h"
#include "image/image_read.h"
#include "cli_harness.h"

namespace {

namespace fs = std::filesystem;

using pv_test::RunResult;
using Capture = pv_test::CliHarness;  // a fresh temporary folder per test
RunResult run_polyview(const std::string& args) { return pv_test::run(args); }

// Two boxes off-center, so a wrong pan sign, axis or principal point moves the silhouette.
const char* kTwoBoxes = R"({"meshes": [
  {"procedural": "box", "transform": {"translate": [0.8, 0.1, 0.0], "scale": [0.3, 0.5, 0.2]}},
  {"procedural": "box", "transform": {"translate": [-0.6, -0.2, 0.3], "scale": 0.25}}]})";

std::vector<glm::dvec3> box_corners(glm::dvec3 center, glm::dvec3 half) {
  std::vector<glm::dvec3> out;
  for (int i = 0; i < 8; ++i) out.push_back(center + half * glm::dvec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
  return out;
}

TEST_F(Capture, SilhouettesMatchTheManifestsCameras) {
  const fs::path scene = dir_ / "boxes.json";
  std::ofstream(scene) << kTwoBoxes;
  pv::CaptureSettings s;
  s.source = scene.string();
  s.pan = {0, 300, 60};
  s.tilt = {-45, 90, 45};
  // 128x96: at 64x48 the boundary pixels of the smaller silhouettes weigh too much in the ratio.
  const int W = 128, H = 96;
  s.width = W;
  s.height = H;
  s.jitter = 5;
  s.seed = 3;
  s.output = dir_ / "om";
  pv::capture_object_movie(s, pv::Backend::Auto);
  const pv::ObjectMovie om = pv::load_object_movie(s.output);
  ASSERT_EQ(om.views.size(), 6u * 3 + 1);
  const glm::dvec3 x = om.frame.x, z = om.frame.z, y = glm::cross(z, x);
  auto to_orf = [&](const glm::dvec3& w) {
    const glm::dvec3 d = w - om.frame.origin;
    return glm::dvec3(glm::dot(d, x), glm::dot(d, y), glm::dot(d, z));
  };
  const std::vector<std::vector<glm::dvec3>> boxes = {box_corners({0.8, 0.1, 0.0}, {0.3, 0.5, 0.2}),
                                                      box_corners({-0.6, -0.2, 0.3}, {0.25, 0.25, 0.25})};
  for (const pv::OmView& v : om.views) {
    SCOPED_TRACE(v.image);
    const pv::Image image = pv::read_image(om.folder / v.image);
    ASSERT_EQ(image.width, W);
    // The expected mask: each box's projected corners' convex hull, filled.
    cv::Mat expected = cv::Mat::zeros(H, W, CV_8U);
    for (const auto& corners : boxes) {
      std::vector<cv::Point> points, hull;
      for (const glm::dvec3& c : corners) {
        const glm::dvec2 p =
            pv::project_to_pixels(pv::intrinsic_matrix(v.intrinsics), pv::camera_rotation(v.pan, v.tilt),
                                  pv::camera_center(om, v), to_orf(c));
        points.emplace_back(static_cast<int>(std::lround(p.x * 256)), static_cast<int>(std::lround(p.y * 256)));
      }
      cv::convexHull(points, hull);
      cv::fillConvexPoly(expected, hull, cv::Scalar(1), cv::LINE_8, 8);  // 8 fractional bits
    }
    int both = 0, either = 0, zeros = 0;
    for (int py = 0; py < H; ++py)
      for (int px = 0; px < W; ++px) {
        const float a = image.rgba[(static_cast<size_t>(py) * W + px) * 4 + 3];
        const bool rendered = a > 0.5f, predicted = expected.at<uint8_t>(py, px) != 0;
        both += rendered && predicted;
        either += rendered || predicted;
        zeros += a == 0.0f;
      }
    EXPECT_GT(static_cast<double>(both) / either, 0.85) << both << " / " << either;
    EXPECT_GT(zeros, W * H / 3);  // transparent background: alpha is the object's mask
  }
}

TEST_F(Capture, ProceduralMeshOmLoadsHasAlphaAndRectifies) {
  pv::CaptureSettings s;
  s.source = "knotted_mug";
  s.pan = {0, 90, 30};
  s.tilt = {0, 60, 30};
  s.width = 64;
  s.height = 48;
  s.output = dir_ / "mug";
  pv::capture_object_movie(s, pv::Backend::Auto);
  const pv::ObjectMovie om = pv::load_object_movie(s.output);
  ASSERT_EQ(om.views.size(), 12u);
  EXPECT_EQ(om.views[0].intrinsics.width, 64);
  EXPECT_DOUBLE_EQ(om.views[0].intrinsics.cx, 31.5);
  for (const pv::OmView& v : om.views) {
    const pv::ImageHeader h = pv::read_image_header(om.folder / v.image);
    EXPECT_TRUE(h.has_alpha);
    const pv::Image image = pv::read_image(om.folder / v.image);
    float lo = 1.0f, hi = 0.0f;
    for (size_t i = 3; i < image.rgba.size(); i += 4)
      lo = std::min(lo, image.rgba[i]), hi = std::max(hi, image.rgba[i]);
    EXPECT_EQ(lo, 0.0f);
    EXPECT_EQ(hi, 1.0f);
  }
  // Every triangle's three views rectified: the canvas holds the whole object (its mask's area
  // changes only by the homography's modest scaling, and nothing touches the border).
  const pv::ViewTriangulation t = pv::triangulate_views(om);
  for (const pv::ViewTriangle& tri : t.triangles) {
    const pv::Rectification r = pv::rectify_triangle(om, tri);
    EXPECT_GE(r.width, 64);
    EXPECT_LE(r.width, 4 * 64);
    const auto rectified = pv::rectify_images(om, r);
    for (int k = 0; k < 3; ++k) {
      const pv::Image original = pv::read_image(om.folder / om.views[r.views[k]].image);
      ASSERT_EQ(rectified[k].width, r.width);
      double a0 = 0, a1 = 0, border = 0;
      glm::dvec2 centroid(0.0);
      for (size_t i = 3; i < original.rgba.size(); i += 4) {
        a0 += original.rgba[i];
        centroid += static_cast<double>(original.rgba[i]) * glm::dvec2((i / 4) % 64, (i / 4) / 64);
      }
      // The homography's area scale at the object: det H / w^3, w = the third row of H p.
      const glm::dmat3& H = r.homographies[k];
      const double w = (H * glm::dvec3(centroid / a0, 1.0)).z;
      const double scale = glm::determinant(H) / (w * w * w);
      for (size_t i = 3; i < rectified[k].rgba.size(); i += 4) {
        a1 += rectified[k].rgba[i];
        const size_t p = i / 4, x = p % r.width, y = p / r.width;
        if (x == 0 || y == 0 || x + 1 == static_cast<size_t>(r.width) || y + 1 == static_cast<size_t>(r.height))
          border += rectified[k].rgba[i];
      }
      EXPECT_NEAR(a1 / (a0 * scale), 1.0, 0.05) << "scale " << scale;
      EXPECT_EQ(border, 0.0);
    }
  }
}

TEST_F(Capture, CommandLineCapturesValidatesAndRectifies) {
  const fs::path om = dir_ / "om";
  RunResult r = run_polyview("om capture sphere --pan 0:90:45 --tilt 0:45:45 --size 32x24 -o " + om.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find((om / "manifest.json").string() + "\n"), std::string::npos) << r.output;
  r = run_polyview("om validate " + om.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("6 views, 32x24"), std::string::npos) << r.output;
  r = run_polyview("om rectify " + om.string() + " --pan 20 --tilt 20 -o " + (dir_ / "rect").string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "rect"), fs::directory_iterator()), 3);
  // Outside the captured range: exit 2, one line naming the manifest and the range.
  r = run_polyview("om rectify " + om.string() + " --pan 200 --tilt 20 -o " + (dir_ / "rect2").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(r.output.rfind(
                (om / "manifest.json").string() + ": pan 200, tilt 20 is outside the captured range (pan 0..90", 0),
            0u)
      << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "rect2"));
  // A manifest naming a missing image: exit 2, located.
  fs::remove(om / "view_0004.png");
  r = run_polyview("om validate " + om.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(r.output.rfind((om / "manifest.json").string() + ": /views/4/image: ", 0), 0u) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  // Bad options: exit 2.
  EXPECT_EQ(run_polyview("om capture sphere --pan 0:90 --tilt 0 --size 32x24 -o " + om.string()).code, 2);
  EXPECT_EQ(run_polyview("om capture sphere --pan 0:90:30 --tilt 0 --size 32 -o " + om.string()).code, 2);
  EXPECT_EQ(run_polyview("om capture nosuchmesh --pan 0:90:30 --tilt 0 --size 32x24 -o " + om.string()).code, 2);
}

}  // namespace
