// Panorama conventions without a GPU: pan/tilt directions (pan to the right, tilt up, z up), the
// texture mapping shared with the dewarp program, the dewarped view's camera (rays and pixels
// agree, the field of view is edge to edge), the CPU dewarp, and load_panorama's checks.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "image/image_io.h"
#include "input_error.h"
#include "pano/dewarp.h"
#include "pano/exposure.h"
#include "pano_fixtures.h"

namespace pv {
namespace {

namespace fs = std::filesystem;

void expect_near(const glm::dvec3& a, const glm::dvec3& b, double tolerance = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(PanoMapping, PanIsToTheRightTiltIsUpZIsUp) {
  expect_near(pan_tilt_direction(0, 0), {1, 0, 0});
  expect_near(pan_tilt_direction(90, 0), {0, -1, 0});  // right of x when z is up: -y
  expect_near(pan_tilt_direction(0, 90), {0, 0, 1});
  expect_near(pan_tilt_direction(180, 0), {-1, 0, 0});
  const PanTilt a = pan_tilt_of(pan_tilt_direction(-123.5, 37.25));
  EXPECT_NEAR(a.pan, -123.5, 1e-12);
  EXPECT_NEAR(a.tilt, 37.25, 1e-12);
  EXPECT_EQ(pan_tilt_of({-1, 0, 0}).pan, 180.0);
}

TEST(PanoMapping, TextureCoordinatesOfBothProjections) {
  const glm::vec4 equirect(0, 0, 0, 0);
  auto uv = [](double pan, double tilt, glm::vec4 map) {
    return glsl::pv_pano_uv(glm::vec3(pan_tilt_direction(pan, tilt)), map);
  };
  EXPECT_NEAR(uv(0, 0, equirect).x, 0.5f, 1e-6);    // the center column
  EXPECT_NEAR(uv(0, 0, equirect).y, 0.5f, 1e-6);    // the horizon
  EXPECT_NEAR(uv(90, 0, equirect).x, 0.75f, 1e-6);  // right of center
  EXPECT_NEAR(uv(-90, 0, equirect).x, 0.25f, 1e-6);
  EXPECT_NEAR(uv(0, 45, equirect).y, 0.25f, 1e-6);  // up is towards the top row
  EXPECT_NEAR(uv(0, -90, equirect).y, 1.0f, 1e-6);
  const glm::vec4 cylinder(1, 1, 0, 0);                      // vfov 90: tan(45) = 1
  EXPECT_NEAR(uv(0, 45, cylinder).y, 0.0f, 1e-6);            // the top edge
  EXPECT_NEAR(uv(30, -26.565051, cylinder).y, 0.75f, 1e-6);  // tan = -0.5
}

TEST(DewarpedView, CameraRaysAndPixelsAgree) {
  DewarpedView v;
  v.pan = 40;
  v.tilt = -25;
  v.fov_y = 70;
  v.width = 320;
  v.height = 200;
  const PinholeCamera c = view_camera(v);
  const glm::dvec2 center(159.5, 99.5);
  expect_near(ray_of_pixel(c, center), pan_tilt_direction(40, -25));
  // The top and bottom edges are fov_y / 2 from the axis (in the vertical plane through it).
  const double top = glm::degrees(std::acos(glm::dot(ray_of_pixel(c, {159.5, -0.5}), pan_tilt_direction(40, -25))));
  EXPECT_NEAR(top, 35.0, 1e-9);
  EXPECT_GT(pan_tilt_of(ray_of_pixel(c, {159.5, 10})).tilt, -25.0);  // up the image is up
  EXPECT_GT(pan_tilt_of(ray_of_pixel(c, {300, 99.5})).pan, 40.0);    // right is right
  for (const glm::dvec2 p : {glm::dvec2(0, 0), glm::dvec2(319, 199), glm::dvec2(12.25, 180.5)}) {
    const auto back = pixel_of_direction(c, 7.0 * ray_of_pixel(c, p));
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR(back->x, p.x, 1e-9);
    EXPECT_NEAR(back->y, p.y, 1e-9);
  }
  EXPECT_FALSE(pixel_of_direction(c, -pan_tilt_direction(40, -25)).has_value());
  v.focal_px = 100.0;  // replaces fov_y
  EXPECT_NEAR(view_camera(v).K[0][0], 100.0, 1e-12);
}

TEST(DewarpedView, StraightUpIsDefined) {
  DewarpedView v;
  v.pan = 30;
  v.tilt = 90;
  const PinholeCamera c = view_camera(v);
  const glm::dmat3 i = c.R * glm::transpose(c.R);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) EXPECT_NEAR(i[a][b], a == b ? 1.0 : 0.0, 1e-12);
  expect_near(ray_of_pixel(c, {319.5, 239.5}), {0, 0, 1});
  // The image's up is the meridian of pan 30: the top edge looks past the zenith towards pan 210.
  EXPECT_NEAR(pan_tilt_of(ray_of_pixel(c, {319.5, 0})).pan, -150.0, 1e-9);
}

TEST(DewarpedView, BadViewsAreNamed) {
  DewarpedView v;
  v.tilt = 95;
  EXPECT_EQ(pv_test::input_error([&] { validate_view(v, "--view"); }),
            "--view: tilt: is 95; expected degrees in [-90, 90]");
  v.tilt = 0;
  v.fov_y = 180;
  EXPECT_NE(pv_test::input_error([&] {
              validate_view(v, "--view");
            }).find("--view: fov: is 180; expected a vertical field of view in (0, 180) degrees"),
            std::string::npos);
}

TEST(DewarpCpu, TheCenterLooksAtPanAndTilt) {
  const Panorama p = pv_test::smooth_panorama(512, 256);
  DewarpedView v;
  v.pan = -60;
  v.tilt = 20;
  v.fov_y = 30;
  v.width = 65;
  v.height = 49;
  const Image image = dewarp_cpu(p, v);
  const glm::dvec3 truth = pv_test::smooth_color(pan_tilt_direction(-60, 20));
  const float* center = &image.rgba[(24 * 65 + 32) * 4];
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(center[k], truth[k], 2e-3);  // bilinear between texel centers
  EXPECT_EQ(center[3], 1.0f);
}

TEST(Exposure, ScalesColorNotAlpha) {
  Image image;
  image.width = image.height = 1;
  image.rgba = {0.1f, 0.2f, 0.4f, 0.5f};
  apply_exposure(image, 1.0);
  EXPECT_FLOAT_EQ(image.rgba[0], 0.2f);
  EXPECT_FLOAT_EQ(image.rgba[2], 0.8f);
  EXPECT_FLOAT_EQ(image.rgba[3], 0.5f);
  apply_exposure(image, -2.0);
  EXPECT_FLOAT_EQ(image.rgba[1], 0.1f);
}

class LoadPanorama : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("polyview_pano_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path image(int w, int h) {
    Image i;
    i.width = w;
    i.height = h;
    i.rgba.assign(static_cast<size_t>(w) * h * 4, 0.5f);
    const fs::path path = dir_ / ("pano_" + std::to_string(w) + "x" + std::to_string(h) + ".png");
    write_image(i, path, ImageFormat::Png, 8, ImageMetadata{});
    return path;
  }
  fs::path dir_;
};

TEST_F(LoadPanorama, EquirectangularIsTwoToOne) {
  const fs::path wide = image(300, 100);
  EXPECT_EQ(pv_test::input_error([&] { load_panorama(wide, PanoProjection::Equirectangular); }),
            wide.string() +
                ": an equirectangular panorama is 2:1 (360 x 180 degrees), found 300x100 (3:1); expected "
                "width = 2 x height, or --projection cylindrical");
  const Panorama p = load_panorama(image(201, 100), PanoProjection::Equirectangular);  // one pixel off is fine
  EXPECT_EQ(p.image.width, 201);
  EXPECT_NEAR(p.image.rgba[0], 0.5f, 0.003f);
}

TEST_F(LoadPanorama, CylinderVerticalFieldOfView) {
  const fs::path strip = image(300, 100);
  const Panorama square = load_panorama(strip, PanoProjection::Cylindrical);
  EXPECT_NEAR(square.vfov, 360.0 / M_PI * std::atan(M_PI / 3.0), 1e-9);  // square pixels on the horizon
  EXPECT_NEAR(cylinder_tan_half(square), M_PI / 3.0, 1e-12);
  EXPECT_EQ(load_panorama(strip, PanoProjection::Cylindrical, 50.0).vfov, 50.0);
  EXPECT_NE(pv_test::input_error([&] {
              load_panorama(strip, PanoProjection::Cylindrical, 190.0);
            }).find(": vfov: is 190.000000; expected a cylinder's vertical field of view in (0, 180) degrees"),
            std::string::npos);
}

TEST_F(LoadPanorama, MissingAndUnreadableFilesAreNamed) {
  const fs::path missing = dir_ / "missing.exr";
  EXPECT_EQ(
      pv_test::input_error([&] { load_panorama(missing, PanoProjection::Equirectangular); }).rfind(missing.string(), 0),
      0u);
  const fs::path junk = dir_ / "junk.png";
  std::ofstream(junk) << "not an image";
  EXPECT_EQ(pv_test::input_error([&] { load_panorama(junk, PanoProjection::Equirectangular); }).rfind(junk.string(), 0),
            0u);
}

}  // namespace
}  // namespace pv
