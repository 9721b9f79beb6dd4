// Hops to close-up shots: a close-up whose point pairs come from known cameras gives back its pan,
// tilt and focal length (exactly, and within 0.05 degree / 1% from whole-pixel clicks); the hop's
// views interpolate the short way round; the composite of a close-up rendered from the same panorama
// matches the wide view where it lies and leaves the rest untouched; degenerate points say why.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "gpu/context.h"
#include "input_error.h"
#include "pano/close_up.h"
#include "pano/dewarp.h"
#include "pano_fixtures.h"

namespace pv {
namespace {

using pv_test::make_view;

// Where a close-up pixel is seen in the wide view, through its true ray.
glm::dvec2 true_view_pixel(const DewarpedView& wide, const DewarpedView& close, const glm::dvec2& px) {
  const std::optional<glm::dvec2> p = pixel_of_direction(view_camera(wide), ray_of_pixel(view_camera(close), px));
  EXPECT_TRUE(p.has_value());
  return p.value_or(glm::dvec2(0.0));
}

// Near the corners, not symmetric.
const std::array<glm::dvec2, 4> kImagePoints = {glm::dvec2(37.2, 52.9), glm::dvec2(771.4, 18.3),
                                                glm::dvec2(755.8, 580.1), glm::dvec2(22.5, 541.7)};

// A close-up of `close`'s size (no pixels unless given) with its points mapped into `wide` by their true rays.
CloseUp make_close_up(const DewarpedView& wide, const DewarpedView& close,
                      const std::array<glm::dvec2, 4>& image_points, bool round_clicks = false) {
  CloseUp c;
  c.file = "shot.jpg";
  c.image.width = close.width;
  c.image.height = close.height;
  c.image_points = image_points;
  c.view = wide;
  for (int i = 0; i < 4; ++i) {
    c.view_points[i] = true_view_pixel(wide, close, image_points[i]);
    if (round_clicks) c.view_points[i] = glm::round(c.view_points[i]);
  }
  return c;
}

double angle_difference(double a, double b) { return std::abs(std::remainder(a - b, 360.0)); }

TEST(CloseUp, RecoversAKnownCloseUpExactly) {
  const DewarpedView wide = make_view(20, -10, 60, 640, 480), close = make_view(28, -14, 15, 800, 600);
  const CloseUp c = make_close_up(wide, close, kImagePoints);
  const glm::dmat3 h = close_up_homography(c, "scene.json");
  const DewarpedView v = close_up_view(c, h);
  const double f = focal_length_px(close);
  std::printf("exact points: pan %.3g tilt %.3g degrees off, focal %.3g relative\n", v.pan - close.pan,
              v.tilt - close.tilt, v.focal_px / f - 1.0);
  EXPECT_NEAR(v.pan, 28.0, 1e-6);
  EXPECT_NEAR(v.tilt, -14.0, 1e-6);
  EXPECT_NEAR(v.focal_px / f, 1.0, 1e-6);
  EXPECT_NEAR(v.fov_y, 15.0, 1e-6);
  EXPECT_EQ(v.width, 800);
  EXPECT_EQ(v.height, 600);
  // The homography maps the corners and the centre to their true wide-view pixels.
  double worst = 0.0;
  for (const glm::dvec2 px : {glm::dvec2(-0.5, -0.5), glm::dvec2(799.5, -0.5), glm::dvec2(799.5, 599.5),
                              glm::dvec2(-0.5, 599.5), glm::dvec2(399.5, 299.5)}) {
    const glm::dvec3 q = h * glm::dvec3(px, 1.0);
    worst = std::max(worst, glm::length(glm::dvec2(q) / q.z - true_view_pixel(wide, close, px)));
  }
  std::printf("homography: corners and centre within %.3g px\n", worst);
  EXPECT_LT(worst, 1e-6);
}

TEST(CloseUp, WholePixelClicksStayWithinAFiftiethOfADegree) {
  const DewarpedView wide = make_view(20, -10, 60, 640, 480), close = make_view(28, -14, 15, 800, 600);
  const CloseUp c = make_close_up(wide, close, kImagePoints, /*round_clicks=*/true);
  const DewarpedView v = close_up_view(c, close_up_homography(c, "scene.json"));
  const double focal_error = v.focal_px / focal_length_px(close) - 1.0;
  std::printf("rounded clicks: pan %.3g tilt %.3g degrees off, focal %.3g relative\n", v.pan - 28.0, v.tilt + 14.0,
              focal_error);
  EXPECT_NEAR(v.pan, 28.0, 0.05);
  EXPECT_NEAR(v.tilt, -14.0, 0.05);
  EXPECT_LT(std::abs(focal_error), 0.01);
}

TEST(CloseUp, RecoversSeededRandomCloseUpsAcrossTheSeamAndNearThePoles) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  double worst_angle = 0.0, worst_focal = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const double fov = 40 + 50 * uniform(rng), tilt = -70 + 140 * uniform(rng), pan = -180 + 360 * uniform(rng);
    const DewarpedView wide = make_view(pan, tilt, fov, 640, 480);
    // The close-up's centre well inside the wide view, a quarter to a tenth of its fov.
    const double close_fov = fov * (0.1 + 0.15 * uniform(rng));
    const double off_pan = (uniform(rng) - 0.5) * 0.3 * fov, off_tilt = (uniform(rng) - 0.5) * 0.3 * fov;
    const glm::dvec3 axis =
        ray_of_pixel(view_camera(wide),
                     glm::dvec2(319.5, 239.5) + focal_length_px(wide) * glm::dvec2(std::tan(glm::radians(off_pan)),
                                                                                   std::tan(glm::radians(off_tilt))));
    const PanTilt a = pan_tilt_of(axis);
    const DewarpedView close = make_view(a.pan, a.tilt, close_fov, 800, 600);
    const DewarpedView v = close_up_view(make_close_up(wide, close, kImagePoints),
                                         close_up_homography(make_close_up(wide, close, kImagePoints), "t"));
    worst_angle = std::max({worst_angle, angle_difference(v.pan, close.pan), std::abs(v.tilt - close.tilt)});
    worst_focal = std::max(worst_focal, std::abs(v.focal_px / focal_length_px(close) - 1.0));
  }
  std::printf("200 random close-ups: worst %.3g degrees, focal %.3g relative\n", worst_angle, worst_focal);
  EXPECT_LT(worst_angle, 1e-6);
  EXPECT_LT(worst_focal, 1e-6);
}

TEST(HopView, StartsAtTheWideViewEndsAtTheCloseUpAndPansTheShortWay) {
  DewarpedView from = make_view(170, 5, 60, 640, 480);
  DewarpedView close = make_view(-170, -10, 15, 800, 600);
  close.focal_px = focal_length_px(close);
  const DewarpedView v0 = hop_view(from, close, 0.0);
  EXPECT_EQ(v0.pan, from.pan);
  EXPECT_EQ(v0.tilt, from.tilt);
  EXPECT_EQ(v0.fov_y, from.fov_y);
  EXPECT_EQ(v0.focal_px, from.focal_px);
  EXPECT_EQ(v0.width, 640);
  EXPECT_EQ(v0.height, 480);

  const DewarpedView v1 = hop_view(from, close, 1.0);
  EXPECT_NEAR(v1.pan, -170.0, 1e-12);
  EXPECT_NEAR(v1.tilt, -10.0, 1e-12);
  EXPECT_NEAR(glm::degrees(2.0 * std::atan(240.0 / focal_length_px(v1))), 15.0, 1e-9);
  EXPECT_NEAR(v1.fov_y, 15.0, 1e-9);
  EXPECT_EQ(v1.width, 640);
  EXPECT_EQ(v1.height, 480);

  // Across +-180, not through 0: 170 -> 175 -> 180 -> -175 -> -170.
  EXPECT_NEAR(angle_difference(hop_view(from, close, 0.25).pan, 175.0), 0.0, 1e-9);
  EXPECT_NEAR(angle_difference(hop_view(from, close, 0.5).pan, 180.0), 0.0, 1e-9);
  EXPECT_NEAR(hop_view(from, close, 0.75).pan, -175.0, 1e-9);
  for (double t = 0.0; t <= 1.0; t += 0.05) EXPECT_GT(std::abs(hop_view(from, close, t).pan), 169.999) << t;

  const DewarpedView mid = hop_view(from, close, 0.5);
  const double f0 = 240.0 / std::tan(glm::radians(30.0)), f1 = 240.0 / std::tan(glm::radians(7.5));
  EXPECT_NEAR(mid.focal_px, 0.5 * (f0 + f1), 1e-9);
  EXPECT_NEAR(mid.tilt, -2.5, 1e-12);
  EXPECT_EQ(focal_length_px(mid), mid.focal_px);
  EXPECT_NEAR(mid.fov_y, glm::degrees(2.0 * std::atan(240.0 / mid.focal_px)), 1e-12);
}

// How a wide-view pixel relates to the close-up: its ray's pixel there (none when behind).
std::optional<glm::dvec2> close_up_pixel(const DewarpedView& wide, const DewarpedView& close, int x, int y) {
  return pixel_of_direction(view_camera(close), ray_of_pixel(view_camera(wide), glm::dvec2(x, y)));
}

struct Regions {
  double inside_max = 0.0;  // the largest channel difference at pixels well inside the close-up
  int inside = 0, outside = 0;
  bool outside_untouched = true;  // bit-exact outside
};

// Compares `out` with `reference`: inside = at least 2 close-up pixels from its edge; outside = more
// than 1.5 pixels beyond it.
Regions compare_regions(const Image& out, const Image& reference, const DewarpedView& wide, const DewarpedView& close) {
  Regions r;
  for (int y = 0; y < wide.height; ++y)
    for (int x = 0; x < wide.width; ++x) {
      const std::optional<glm::dvec2> p = close_up_pixel(wide, close, x, y);
      const size_t i = (static_cast<size_t>(y) * wide.width + x) * 4;
      const bool inside = p && p->x > 2 && p->y > 2 && p->x < close.width - 3 && p->y < close.height - 3;
      const bool outside = !p || p->x < -2 || p->y < -2 || p->x > close.width + 1 || p->y > close.height + 1;
      if (inside) {
        ++r.inside;
        for (int k = 0; k < 4; ++k)
          r.inside_max = std::max(r.inside_max, double(std::abs(out.rgba[i + k] - reference.rgba[i + k])));
      } else if (outside) {
        ++r.outside;
        for (int k = 0; k < 4; ++k)
          r.outside_untouched = r.outside_untouched && out.rgba[i + k] == reference.rgba[i + k];
      }
    }
  return r;
}

class CloseUpComposite : public ::testing::Test {
 protected:
  void SetUp() override {
    close_up = make_close_up(wide, close, kImagePoints);
    close_up.image = dewarp_cpu(pano, close);  // a true narrow view of the same panorama
    recovered = close_up_view(close_up, close_up_homography(close_up, "scene.json"));
    background = dewarp_cpu(pano, wide);
  }
  Image composite(double alpha, const DewarpedView& view) const {
    Image out = background;
    composite_close_up(out, view_camera(wide), close_up, view, alpha);
    return out;
  }
  const Panorama pano = pv_test::smooth_panorama(1024, 512);
  const DewarpedView wide = make_view(20, -10, 60, 640, 480), close = make_view(28, -14, 15, 800, 600);
  CloseUp close_up;
  DewarpedView recovered;
  Image background;
};

TEST_F(CloseUpComposite, MatchesTheWideViewInsideAndLeavesTheRestUntouched) {
  const Regions r = compare_regions(composite(1.0, recovered), background, wide, close);
  // Both sample the same smooth panorama bilinearly: the close-up (0.025 degree pixels) resampled once
  // more (OpenCV places its taps to 1/32 pixel) against the wide view's direct lookup (texels 0.35
  // degrees). Measured 8.0e-6; the tolerance is 1e-4.
  std::printf("alpha 1: %d pixels inside, max difference %.3g; %d outside untouched: %d\n", r.inside, r.inside_max,
              r.outside, r.outside_untouched);
  EXPECT_GT(r.inside, 15000);
  EXPECT_GT(r.outside, 200000);
  EXPECT_LT(r.inside_max, 1e-4);
  EXPECT_TRUE(r.outside_untouched);

  // The tolerance is tight enough to see a close-up misplaced by 0.05 degree (2 close-up pixels).
  DewarpedView shifted = recovered;
  shifted.pan += 0.05;
  const double misplaced = compare_regions(composite(1.0, shifted), background, wide, close).inside_max;
  std::printf("misplaced by 0.05 degree: max difference %.3g\n", misplaced);
  EXPECT_GT(misplaced, 1e-4);
}

TEST_F(CloseUpComposite, PaintsTheCloseUpWhereItLies) {
  // A constant close-up, so the composite cannot pass by leaving the wide view as it was.
  for (size_t i = 0; i < close_up.image.rgba.size(); i += 4) {
    close_up.image.rgba[i] = 0.2f;
    close_up.image.rgba[i + 1] = 0.4f;
    close_up.image.rgba[i + 2] = 0.6f;
    close_up.image.rgba[i + 3] = 1.0f;
  }
  Image expected = background;
  for (int y = 0; y < wide.height; ++y)
    for (int x = 0; x < wide.width; ++x) {
      const std::optional<glm::dvec2> p = close_up_pixel(wide, close, x, y);
      if (p && p->x > 2 && p->y > 2 && p->x < close.width - 3 && p->y < close.height - 3) {
        float* e = &expected.rgba[(static_cast<size_t>(y) * wide.width + x) * 4];
        e[0] = 0.2f, e[1] = 0.4f, e[2] = 0.6f, e[3] = 1.0f;
      }
    }
  const Regions r = compare_regions(composite(1.0, recovered), expected, wide, close);
  EXPECT_LT(r.inside_max, 1e-6);
  EXPECT_TRUE(r.outside_untouched);
}

TEST_F(CloseUpComposite, PaintsOnlyRaysInFrontWhenACornerIsBehindTheCamera) {
  // An output of fov 170 (176 degrees across) whose axis is 90 degrees from the close-up's: half the
  // close-up is behind it (the whole frame is warped), and half of the close-up's antipode is in front
  // of it, where the homography alone would paint the close-up mirrored.
  const DewarpedView side = make_view(28 + 90, 0, 170, 640, 480);
  for (size_t i = 0; i < close_up.image.rgba.size(); ++i) close_up.image.rgba[i] = (i % 4 == 3) ? 1.0f : 0.5f;
  Image out;
  out.width = side.width;
  out.height = side.height;
  out.rgba.assign(static_cast<size_t>(side.width) * side.height * 4, 0.25f);
  const Image before = out;
  composite_close_up(out, view_camera(side), close_up, recovered, 1.0);
  int antipodal = 0, painted_antipodal = 0;
  for (int y = 0; y < side.height; ++y)
    for (int x = 0; x < side.width; ++x) {
      const std::optional<glm::dvec2> p =
          pixel_of_direction(view_camera(close), -ray_of_pixel(view_camera(side), glm::dvec2(x, y)));
      if (!(p && p->x > 0 && p->y > 0 && p->x < close.width - 1 && p->y < close.height - 1)) continue;
      ++antipodal;
      const size_t i = (static_cast<size_t>(y) * side.width + x) * 4;
      if (out.rgba[i] != before.rgba[i]) ++painted_antipodal;
    }
  Image expected = before;  // 0.5 wherever the close-up lies
  for (int y = 0; y < side.height; ++y)
    for (int x = 0; x < side.width; ++x) {
      const std::optional<glm::dvec2> p = close_up_pixel(side, close, x, y);
      if (p && p->x > 2 && p->y > 2 && p->x < close.width - 3 && p->y < close.height - 3)
        for (int k = 0; k < 4; ++k)
          expected.rgba[(static_cast<size_t>(y) * side.width + x) * 4 + k] = k == 3 ? 1.0f : 0.5f;
    }
  const Regions r = compare_regions(out, expected, side, close);
  std::printf("corner behind: %d pixels inside, %d antipodal (%d painted)\n", r.inside, antipodal, painted_antipodal);
  EXPECT_GT(r.inside, 1000);
  EXPECT_LT(r.inside_max, 1e-6);
  EXPECT_GT(antipodal, 1000);
  EXPECT_EQ(painted_antipodal, 0);
  EXPECT_TRUE(r.outside_untouched);
}

TEST_F(CloseUpComposite, AlphaZeroLeavesTheImageAndAlphaHalfIsTheMean) {
  EXPECT_TRUE(composite(0.0, recovered).rgba == background.rgba);
  const Image full = composite(1.0, recovered), half = composite(0.5, recovered);
  Image mean = background;
  for (size_t i = 0; i < mean.rgba.size(); ++i) mean.rgba[i] = 0.5f * (full.rgba[i] + background.rgba[i]);
  const Regions r = compare_regions(half, mean, wide, close);
  std::printf("alpha 0.5: max difference from the mean %.3g at %d pixels\n", r.inside_max, r.inside);
  EXPECT_LT(r.inside_max, 1e-6);
  EXPECT_TRUE(compare_regions(half, background, wide, close).outside_untouched);
}

TEST(CloseUp, DegeneratePointsSayWhichAndWhy) {
  const DewarpedView wide = make_view(20, -10, 60, 640, 480), close = make_view(28, -14, 15, 800, 600);
  const CloseUp good = make_close_up(wide, close, kImagePoints);
  auto error = [](const CloseUp& c) { return pv_test::input_error([&] { close_up_homography(c, "scene.json"); }); };
  EXPECT_EQ(error(good), "");

  CloseUp repeated = good;
  repeated.image_points[2] = repeated.image_points[0] + glm::dvec2(0.3, 0.4);
  std::string e = error(repeated);
  EXPECT_NE(e.find("scene.json: /image_points/0, /image_points/2: repeated points: image_points[0] (37.2, 52.9) and "
                   "image_points[2] (37.5, 53.3) are less than a pixel apart in the close-up shot.jpg"),
            std::string::npos)
      << e;

  CloseUp repeated_view = good;
  repeated_view.view_points[3] = repeated_view.view_points[1];
  e = error(repeated_view);
  EXPECT_NE(e.find("/view_points/1, /view_points/3: repeated points: view_points[1]"), std::string::npos) << e;

  CloseUp collinear = good;  // view point 1 halfway between 0 and 2
  collinear.view_points[1] = 0.5 * (collinear.view_points[0] + collinear.view_points[2]) + glm::dvec2(0.2, -0.3);
  e = error(collinear);
  EXPECT_NE(e.find("/view_points/0, /view_points/1, /view_points/2: collinear points: view_points[0]"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("lie on one line"), std::string::npos) << e;

  CloseUp collinear_image = good;  // image point 3 halfway between 0 and 1
  collinear_image.image_points[3] = glm::mix(good.image_points[0], good.image_points[1], 0.5);
  e = error(collinear_image);
  EXPECT_NE(e.find("/image_points/0, /image_points/1, /image_points/3: collinear points"), std::string::npos) << e;

  CloseUp not_finite = good;
  not_finite.view_points[2].x = std::nan("");
  EXPECT_NE(error(not_finite).find("/view_points/2: view_points[2] (nan, "), std::string::npos) << error(not_finite);

  CloseUp outside = good;
  outside.image_points[1] = glm::dvec2(810, 20);
  EXPECT_NE(error(outside).find("image_points[1] (810, 20) is outside the 800x600 close-up shot.jpg"),
            std::string::npos)
      << error(outside);

  CloseUp mirrored = good;  // the view points in the opposite turning order
  std::swap(mirrored.view_points[1], mirrored.view_points[3]);
  EXPECT_NE(error(mirrored).find("mirrored"), std::string::npos) << error(mirrored);

  CloseUp crossed = good;  // two neighbours swapped: a bow tie
  std::swap(crossed.view_points[2], crossed.view_points[3]);
  EXPECT_NE(error(crossed).find("the point orders cross"), std::string::npos) << error(crossed);
}

TEST(CloseUpGpu, RecoversAGpuCloseUpOfInteriorExr) {
  PV_REQUIRE_INTERIOR_EXR();
  const Panorama pano = load_panorama(pv_test::kInteriorExr, PanoProjection::Equirectangular);
  std::unique_ptr<GlContext> context = create_gl_context(Backend::Auto);
  PanoramaDewarper dewarper(*context, pano);
  const DewarpedView wide = make_view(-50, -20, 60, 640, 480), close = make_view(-58, -32, 12, 1024, 768);
  CloseUp c = make_close_up(
      wide, close,
      {glm::dvec2(41.3, 60.2), glm::dvec2(990.6, 25.1), glm::dvec2(970.4, 741.8), glm::dvec2(30.7, 700.5)});
  c.image = dewarper.render(close);
  const DewarpedView v = close_up_view(c, close_up_homography(c, "scene.json"));
  std::printf("interior.exr close-up: pan %.3g tilt %.3g degrees off, focal %.3g relative\n", v.pan - close.pan,
              v.tilt - close.tilt, v.focal_px / focal_length_px(close) - 1.0);
  EXPECT_NEAR(v.pan, -58.0, 0.01);
  EXPECT_NEAR(v.tilt, -32.0, 0.01);

  // Over the GPU's wide view: where the close-up lies the two agree to the panorama's resolution.
  const Image background = dewarper.render(wide);
  Image out = background;
  composite_close_up(out, view_camera(wide), c, v, 1.0);
  const Regions r = compare_regions(out, background, wide, close);
  std::vector<double> relative;
  for (int y = 0; y < wide.height; ++y)
    for (int x = 0; x < wide.width; ++x) {
      const std::optional<glm::dvec2> p = close_up_pixel(wide, close, x, y);
      if (!(p && p->x > 2 && p->y > 2 && p->x < close.width - 3 && p->y < close.height - 3)) continue;
      const size_t i = (static_cast<size_t>(y) * wide.width + x) * 4;
      double worst = 0.0;
      for (int k = 0; k < 3; ++k)
        worst = std::max(worst, std::abs(out.rgba[i + k] - background.rgba[i + k]) /
                                    std::max(1.0, double(std::abs(background.rgba[i + k]))));
      relative.push_back(worst);
    }
  std::sort(relative.begin(), relative.end());
  const double median = relative[relative.size() / 2], p99 = relative[relative.size() * 99 / 100];
  std::printf("interior.exr composite: %d pixels inside, median %.3g p99 %.3g relative; outside untouched %d\n",
              r.inside, median, p99, r.outside_untouched);
  EXPECT_LT(median, 1e-4);  // measured 1.7e-6 and 1.2e-4 on llvmpipe
  EXPECT_LT(p99, 1e-3);
  EXPECT_TRUE(r.outside_untouched);
}

}  // namespace
}  // namespace pv
