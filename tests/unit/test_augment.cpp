// Augmented panoramas: objects keep contact with their SRF plane while the view pans and zooms,
// shadows fall away from the light, layers compose in the paper's order and by depth.
#include <gtest/gtest.h>

#include <filesystem>

#include <glm/gtc/matrix_transform.hpp>

#include "augment/augmented_renderer.h"
#include "augment/layer_homography.h"
#include "augment/layer_warp.h"
#include "ibr/view_geometry.h"
#include "augment_fixtures.h"
#include "core/error.h"
#include "pano/dewarp.h"
#include "pano/dewarped_view.h"
#include "pano_fixtures.h"

namespace {

using pv_test::disc;
using pv_test::dot_at;

std::filesystem::path temp_folder(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("pv_augment_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

pv::Scene flat_scene(const std::filesystem::path& dir, float grey) {
  pv::Scene s;
  s.file = "test.json";
  s.mode = pv::ProjectionMode::Augmented;
  s.output.width = 320;
  s.output.height = 240;
  s.augmented.panorama = pv_test::write_flat_panorama(dir / "flat.exr", grey);
  s.augmented.view = {20.0, -35.0, 50.0, 0.0, 320, 240};
  s.augmented.srfs = {pv_test::srf_on_axes(20.0, -40.0, 300.0)};
  return s;
}

pv::OmPlacement placement(const std::string& om, glm::dvec2 position, double scale) {
  pv::OmPlacement p;
  p.object_movie = om;
  p.position = position;
  p.scale = scale;
  p.views = pv::OmViewChoice::Nearest;
  return p;
}

// The centroid of the pixels brighter than the background by more than `threshold`.
glm::dvec2 bright_centroid(const pv::Image& image, float background, float threshold) {
  glm::dvec2 sum(0.0);
  double total = 0.0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double w = image.rgba[(size_t(y) * image.width + x) * 4] - background;
      if (w > threshold) sum += w * glm::dvec2(x, y), total += w;
    }
  return total > 0.0 ? sum / total : glm::dvec2(-1.0);
}

// The ray through a pixel meets the plane z = O.z of an SRF with PRF-aligned axes there.
glm::dvec2 on_floor(const pv::PinholeCamera& camera, const pv::SrfSolution& srf, const glm::dvec2& pixel) {
  const glm::dvec3 ray = pv::ray_of_pixel(camera, pixel);
  const glm::dvec3 n = srf.rotation[2];
  const glm::dvec3 p = ray * (glm::dot(n, srf.origin) / glm::dot(n, ray));
  const glm::dvec3 local = glm::transpose(srf.rotation) * (p - srf.origin);
  return {local.x, local.y};
}

TEST(AugmentContact, ContactPointStaysOnThePlaneWhileTheViewPansAndZooms) {
  const auto dir = temp_folder("contact");
  // Every view shows a dot where the ORF point (0, 0, base_z) is: the object's contact point.
  pv_test::write_synthetic_om(dir / "om", 160, 120, dot_at({0.0, 0.0, -1.0}));
  pv::Scene scene = flat_scene(dir, 0.0f);
  scene.augmented.placements = {placement((dir / "om").string(), {150.0, 120.0}, 40.0)};
  scene.augmented.placements[0].yaw = 35.0;
  scene.augmented.placements[0].rotation = glm::dmat3(glm::rotate(glm::mat4(1.0f), glm::radians(20.0f), {0, 0, 1}));
  pv::AugmentedRenderer renderer(scene, pv::Backend::Auto);
  double worst = 0.0;
  int frames = 0;
  for (double pan = 0.0; pan <= 40.0; pan += 5.0)
    for (double fov : {30.0, 50.0, 70.0}) {
      scene.augmented.view.pan = pan;
      scene.augmented.view.fov_y = fov;
      renderer.set_scene(scene);
      const pv::Image image = renderer.render(0);
      const pv::PinholeCamera camera = pv::view_camera(renderer.info().view);
      const auto truth = pv::pixel_of_direction(camera, renderer.info().objects[0].contact);
      ASSERT_TRUE(truth.has_value());
      if (truth->x < 5 || truth->y < 5 || truth->x > 315 || truth->y > 235) continue;  // the dot must be whole
      const glm::dvec2 seen = bright_centroid(image, 0.0f, 0.02f);
      worst = std::max(worst, glm::length(seen - *truth));
      ++frames;
    }
  EXPECT_GE(frames, 15);
  EXPECT_LE(worst, 1.0) << "the contact point left the plane's projection by " << worst << " px";
  std::filesystem::remove_all(dir);
}

TEST(AugmentContact, PlacedObjectStandsOnItsPosition) {
  const auto dir = temp_folder("place");
  pv_test::write_synthetic_om(dir / "om", 32, 24, disc({1, 1, 1}, 6));
  pv::Scene scene = flat_scene(dir, 0.2f);
  scene.augmented.placements = {placement((dir / "om").string(), {80.0, -40.0}, 25.0)};
  pv::AugmentedRenderer renderer(scene, pv::Backend::Auto);
  const pv::SrfSolution& srf = renderer.info().srfs[0];
  const pv::PlacedObject& o = renderer.info().objects[0];
  const glm::dvec3 local = glm::transpose(srf.rotation) * (o.contact - srf.origin);
  EXPECT_NEAR(local.x, 80.0, 1e-6);
  EXPECT_NEAR(local.y, -40.0, 1e-6);
  EXPECT_NEAR(local.z, 0.0, 1e-6);
  // base_z = -1: the center is one ORF unit (times the scale) above the contact, along the SRF's z.
  const glm::dvec3 up = glm::transpose(srf.rotation) * (o.center - o.contact);
  EXPECT_NEAR(up.z, 25.0, 1e-6);
  EXPECT_NEAR(glm::length(glm::dvec2(up)), 0.0, 1e-6);
  std::filesystem::remove_all(dir);
}

// The shadow layer alone (the object would hide part of it): the alpha-weighted center of the
// warped shadow map on the SRF's x-y plane, relative to the contact point.
glm::dvec2 shadow_offset(const pv::AugmentedRenderer& renderer, pv::OmViewSource& source, const glm::dvec3& light) {
  const pv::PinholeCamera camera = pv::view_camera(renderer.info().view);
  const pv::SrfSolution& srf = renderer.info().srfs[0];
  const pv::PlacedObject& object = renderer.info().objects[0];
  const glm::dvec3 l = srf.rotation * glm::normalize(light);
  const pv::OmViewImage& map = source.view(pv::orf_direction(object, l));
  const glm::dmat3 h = pv::view_homography(
      camera, pv::shadow_points(object, map, l, pv::shadow_plane(srf, pv::ShadowPlane::XY), renderer.info().base_z[0]));
  const pv::WarpedLayer layer = pv::warp_layer(map.image, h, camera.width, camera.height);
  glm::dvec2 sum(0.0);
  double total = 0.0;
  for (int y = 0; y < layer.height; ++y)
    for (int x = 0; x < layer.width; ++x) {
      const double a = layer.rgba[(size_t(y) * layer.width + x) * 4 + 3];
      sum += a * on_floor(camera, srf, {x + layer.x0, y + layer.y0}), total += a;
    }
  EXPECT_GT(total, 10.0) << "the shadow is in view";
  const glm::dvec3 c = glm::transpose(srf.rotation) * (object.contact - srf.origin);
  return sum / total - glm::dvec2(c);
}

// A ball of radius r resting on the plane casts, under parallel light at elevation e, a shadow
// whose center lies r / tan(e) (times the scale) from the contact point, away from the light.
// The lights point at captured directions, so the nearest view is the light's own.
TEST(AugmentShadow, FallsAwayFromTheLightAndLengthensAsItLowers) {
  const auto dir = temp_folder("shadow");
  const double r = 0.5, scale = 30.0;
  pv_test::write_synthetic_om(dir / "om", 64, 48, pv_test::ball({1, 1, 1}, r), -r);
  pv::Scene scene = flat_scene(dir, 0.5f);
  scene.augmented.placements = {placement((dir / "om").string(), {150.0, 120.0}, scale)};
  scene.augmented.placements[0].shadow.enabled = true;
  scene.augmented.placements[0].shadow.opacity = 0.8;
  pv::AugmentedRenderer renderer(scene, pv::Backend::Auto);
  pv::OmViewSource source(pv::load_object_movie(dir / "om"), pv::OmViewChoice::Nearest, {});
  for (const double pan : {0.0, 90.0, 180.0, 240.0}) {
    const glm::dvec2 from(std::cos(glm::radians(pan)), std::sin(glm::radians(pan)));
    double length[2] = {0.0, 0.0};
    for (const int elevation : {60, 30}) {
      const glm::dvec3 light(std::cos(glm::radians(double(elevation))) * from,
                             std::sin(glm::radians(double(elevation))));
      const glm::dvec2 offset = shadow_offset(renderer, source, light);
      const double angle = glm::degrees(std::acos(glm::dot(glm::normalize(offset), -from)));
      EXPECT_LT(angle, 2.0) << "light from pan " << pan << ", elevation " << elevation << ": the shadow is at ("
                            << offset.x << ", " << offset.y << ")";
      const double expected = scale * r / std::tan(glm::radians(double(elevation)));
      EXPECT_NEAR(glm::length(offset), expected, 0.2 * expected)
          << "light from pan " << pan << ", elevation " << elevation;
      length[elevation == 30] = glm::length(offset);
    }
    EXPECT_GT(length[1], 2.0 * length[0]) << "a lower light casts a longer shadow (pan " << pan << ")";
  }
  std::filesystem::remove_all(dir);
}

// Near a wall the paper casts onto the SRF's y-z or x-z plane: every shadow-map pixel lands on the
// chosen plane, and the contact point's shadow is the contact point when it lies on that plane.
TEST(AugmentShadow, MapPixelsLandOnTheChosenPlane) {
  const auto dir = temp_folder("planes");
  pv_test::write_synthetic_om(dir / "om", 64, 48, pv_test::ball({1, 1, 1}, 0.5), -0.5);
  pv::Scene scene = flat_scene(dir, 0.5f);
  scene.augmented.placements = {placement((dir / "om").string(), {0.0, 0.0}, 30.0)};  // at O: on all three planes' line
  pv::AugmentedRenderer renderer(scene, pv::Backend::Auto);
  pv::OmViewSource source(pv::load_object_movie(dir / "om"), pv::OmViewChoice::Nearest, {});
  const pv::SrfSolution& srf = renderer.info().srfs[0];
  const pv::PlacedObject& object = renderer.info().objects[0];
  for (const auto& [plane, light] : {std::pair{pv::ShadowPlane::XY, glm::dvec3(0.3, 0.2, 1.0)},
                                     std::pair{pv::ShadowPlane::YZ, glm::dvec3(-1.0, 0.2, 0.4)},
                                     std::pair{pv::ShadowPlane::XZ, glm::dvec3(0.2, -1.0, 0.4)}}) {
    const glm::dvec3 l = srf.rotation * glm::normalize(light);
    const pv::OmViewImage& map = source.view(pv::orf_direction(object, l));
    const pv::ShadowPlaneGeometry geometry = pv::shadow_plane(srf, plane);
    const glm::dmat3 cast = pv::shadow_points(object, map, l, geometry, -0.5);
    for (const glm::dvec2 p : {glm::dvec2(0, 0), glm::dvec2(63, 0), glm::dvec2(0, 47), glm::dvec2(31.5, 23.5)}) {
      const glm::dvec3 s = cast * glm::dvec3(p, 1.0);
      EXPECT_NEAR(glm::dot(geometry.normal, s - geometry.point), 0.0, 1e-6) << "plane " << int(plane);
    }
    const glm::dvec2 contact_pixel = pv::project_to_pixels(map.K, map.R, map.center, glm::dvec3(0.0, 0.0, -0.5));
    EXPECT_LT(glm::length(cast * glm::dvec3(contact_pixel, 1.0) - object.contact), 1e-6) << "plane " << int(plane);
  }
  std::filesystem::remove_all(dir);
}

TEST(AugmentCompose, NearerObjectCoversFartherWhateverTheSceneOrder) {
  const auto dir = temp_folder("order");
  pv_test::write_synthetic_om(dir / "red", 64, 48, disc({1, 0, 0}, 20));
  pv_test::write_synthetic_om(dir / "green", 64, 48, disc({0, 1, 0}, 20));
  pv::Scene scene = flat_scene(dir, 0.1f);
  // The far (green, smaller) object's center on the ray through the near (red) one's: the SRF's
  // axes are the PRF's, its origin O = 1000 pan_tilt_direction(20, -40), each center scale above its contact.
  const glm::dvec3 o = 1000.0 * pv::pan_tilt_direction(20.0, -40.0);
  const glm::dvec3 near_center = o + glm::dvec3(50.0, 0.0, 30.0);
  const double t = (o.z + 10.0) / near_center.z;  // > 1: farther along the same ray
  scene.augmented.placements = {
      placement((dir / "red").string(), {50.0, 0.0}, 30.0),
      placement((dir / "green").string(), {t * near_center.x - o.x, t * near_center.y - o.y}, 10.0)};
  for (int swap = 0; swap < 2; ++swap) {
    if (swap) std::swap(scene.augmented.placements[0], scene.augmented.placements[1]);
    pv::AugmentedRenderer renderer(scene, pv::Backend::Auto);
    const pv::Image image = renderer.render(0);
    const pv::PinholeCamera camera = pv::view_camera(renderer.info().view);
    const size_t red = swap ? 1 : 0;
    const auto p = pv::pixel_of_direction(camera, renderer.info().objects[red].center);
    ASSERT_TRUE(p.has_value());
    const float* px = &image.rgba[(size_t(std::lround(p->y)) * image.width + size_t(std::lround(p->x))) * 4];
    EXPECT_GT(px[0], 0.9f) << "the nearer (red) object must be on top, scene order " << swap;
    EXPECT_LT(px[1], 0.1f);
  }
  std::filesystem::remove_all(dir);
}

TEST(AugmentCompose, ShadowGoesUnderTheObject) {
  const auto dir = temp_folder("under");
  pv_test::write_synthetic_om(dir / "om", 64, 48, disc({1, 1, 1}, 12));
  pv::Scene scene = flat_scene(dir, 0.5f);
  scene.augmented.placements = {placement((dir / "om").string(), {150.0, 120.0}, 30.0)};
  scene.augmented.placements[0].shadow.enabled = true;
  scene.augmented.placements[0].shadow.opacity = 1.0;
  scene.augmented.placements[0].shadow.light = glm::normalize(glm::dvec3(-0.3, 0.0, 1.0));
  pv::AugmentedRenderer renderer(scene, pv::Backend::Auto);
  const pv::Image image = renderer.render(0);
  const pv::PinholeCamera camera = pv::view_camera(renderer.info().view);
  const auto p = pv::pixel_of_direction(camera, renderer.info().objects[0].center);
  const float* px = &image.rgba[(size_t(std::lround(p->y)) * image.width + size_t(std::lround(p->x))) * 4];
  EXPECT_NEAR(px[0], 1.0f, 1e-3f) << "the object is drawn over its shadow, undarkened";
  std::filesystem::remove_all(dir);
}

TEST(AugmentScene, OutsideTheCapturedRangeNamesThePlacement) {
  const auto dir = temp_folder("range");
  pv_test::write_synthetic_om(dir / "om", 32, 24, disc({1, 1, 1}, 6));
  pv::Scene scene = flat_scene(dir, 0.2f);
  scene.augmented.placements = {placement((dir / "om").string(), {150.0, 120.0}, 30.0)};
  scene.augmented.placements[0].views = pv::OmViewChoice::Morph;
  scene.augmented.placements[0].shadow.enabled = true;
  scene.augmented.placements[0].shadow.light = {0.0, 0.0, 1.0};  // overhead: tilt 90, above the OM's 60
  pv::AugmentedRenderer renderer(scene, pv::Backend::Auto);
  try {
    renderer.render(0);
    FAIL() << "expected an InputError";
  } catch (const pv::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("outside the captured range"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/augmented_panorama/placements/0/shadow"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace

namespace {

// The hop of the paper's browsing module on a close-up made by dewarping interior.exr at a narrow
// field of view (so the true close-up camera is known): at progress 1 the view is the close-up's
// and the frame is the close-up itself; at 0 it is the browsing view with no close-up drawn.
TEST(AugmentHop, EndsOnTheCloseUpAndStartsWithoutIt) {
  PV_REQUIRE_INTERIOR_EXR();
  const auto dir = temp_folder("hop");
  const pv::DewarpedView truth{-50.0, -33.7, 12.0, 0.0, 480, 360};
  const pv::Panorama pano = pv::load_panorama(pv_test::kInteriorExr, pv::PanoProjection::Equirectangular);
  pv::write_image(pv::dewarp_cpu(pano, truth), dir / "close.exr", pv::ImageFormat::Exr, 32, {});
  pv::Scene scene;
  scene.file = "hop.json";
  scene.mode = pv::ProjectionMode::Augmented;
  scene.output.width = 480;
  scene.output.height = 360;
  scene.augmented.panorama = pv_test::kInteriorExr;
  scene.augmented.view = {-58.0, -32.0, 50.0, 0.0, 480, 360};
  pv::CloseUpSpec c;
  c.id = "desk";
  c.image = (dir / "close.exr").string();
  c.view = {-58.0, -32.0, 50.0, 0.0, 640, 480};
  const pv::PinholeCamera close_camera = pv::view_camera(truth);
  pv::DewarpedView clicked{-58.0, -32.0, 50.0, 0.0, 640, 480};
  const pv::PinholeCamera click_camera = pv::view_camera(clicked);
  c.image_points = {glm::dvec2(60, 45), glm::dvec2(425, 70), glm::dvec2(440, 325), glm::dvec2(35, 305)};
  for (size_t i = 0; i < 4; ++i)  // clicked to a hundredth of a pixel
    c.view_points[i] =
        glm::round(100.0 * *pv::pixel_of_direction(click_camera, pv::ray_of_pixel(close_camera, c.image_points[i]))) /
        100.0;
  scene.augmented.close_ups = {c};
  scene.augmented.hop.close_up = 0;
  pv::AugmentedRenderer renderer(scene, pv::Backend::Auto);
  const pv::Image start = renderer.render(0);
  scene.augmented.hop.close_up = -1;
  renderer.set_scene(scene);
  EXPECT_EQ(renderer.render(0).rgba, start.rgba) << "progress 0 draws no close-up";

  scene.augmented.hop = {0, 1.0};
  renderer.set_scene(scene);
  EXPECT_NEAR(renderer.info().view.pan, truth.pan, 0.01);
  EXPECT_NEAR(renderer.info().view.tilt, truth.tilt, 0.01);
  EXPECT_NEAR(pv::focal_length_px(renderer.info().view), pv::focal_length_px(truth),
              0.002 * pv::focal_length_px(truth));
  const pv::Image end = renderer.render(0);
  const pv::Image close = pv::read_image(dir / "close.exr");
  double worst = 0.0;
  for (int y = 2; y < end.height - 2; ++y)
    for (int x = 2; x < end.width - 2; ++x)
      for (int k = 0; k < 3; ++k) {
        const size_t i = (size_t(y) * end.width + x) * 4 + k;
        worst = std::max(worst, std::abs(double(end.rgba[i]) - close.rgba[i]) / (0.05 + close.rgba[i]));
      }
  EXPECT_LT(worst, 0.05) << "at progress 1 the frame is the close-up (relative difference)";
  std::filesystem::remove_all(dir);
}

}  // namespace
