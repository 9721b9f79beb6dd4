// Scene loading, the "augmented_panorama" section: a full scene loads into the right values, and
// each bad input is rejected with the file, the exact JSON pointer and what was expected.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "scene/scene.h"

namespace pv {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// A temporary folder holding the files the loader checks exist (it only checks; it reads none):
// pano.exr, close.png and an object movie om/ with its manifest.json.
class AugmentedScene : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("pv_scene_augmented_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "om");
    for (const char* name : {"pano.exr", "close.png", "om/manifest.json"}) std::ofstream(dir_ / name) << "dummy";
  }
  void TearDown() override { fs::remove_all(dir_); }

  Scene parse(const Json& scene) const { return parse_scene(scene, "scene.json", dir_); }
  std::string in_dir(const std::string& name) const { return (dir_ / name).lexically_normal().string(); }

  // Expects an InputError at `pointer` whose message is "scene.json: POINTER: ..." and contains `words`.
  void expect_rejected(const Json& scene, const std::string& pointer, const std::string& words) const {
    try {
      parse(scene);
      ADD_FAILURE() << "accepted: " << scene.dump();
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(e.file(), "scene.json") << what;
      EXPECT_EQ(e.where(), pointer) << what;
      EXPECT_EQ(what.rfind("scene.json: " + pointer + ": ", 0), 0u) << what;
      EXPECT_NE(e.message().find(words), std::string::npos) << what;
    }
  }

  // The good scene with the value at `pointer` (under /augmented_panorama) replaced.
  static Json with(const std::string& pointer, const Json& value) {
    Json s = good();
    s[Json::json_pointer("/augmented_panorama" + pointer)] = value;
    return s;
  }
  // The good scene with the member `key` of the object at `pointer` (under /augmented_panorama) removed.
  static Json without(const std::string& pointer, const std::string& key) {
    Json s = good();
    s[Json::json_pointer("/augmented_panorama" + pointer)].erase(key);
    return s;
  }

  // Every field given, most of them away from their defaults.
  static Json good() {
    return Json::parse(R"({
      "output": {"width": 320, "height": 240},
      "augmented_panorama": {
        "panorama": "pano.exr",
        "projection": "equirectangular",
        "exposure": 1.5,
        "view": {"pan": 20, "tilt": -35, "fov_y": 50},
        "srfs": [
          {"id": "floor", "view": {"pan": 20, "tilt": -30, "fov_y": 60, "width": 640, "height": 480},
           "points": [[320, 300], [420, 310], [250, 320], [322, 200]], "solution": "left_handed"},
          {"id": "desk", "view": {"pan": -58, "tilt": -32, "focal_px": 500, "width": 640, "height": 480},
           "points": [[536.5, 272.5], [517, 240], [300, 279], [564, 162.5]]}
        ],
        "placements": [
          {"object_movie": "om", "srf": "desk", "position": [150, 120], "scale": 40, "yaw": 35,
           "rotation": {"axis": [0, 0, 1], "degrees": 90}, "base_z": -1, "views": "nearest",
           "shadow": {"light": [3, 0, 4], "plane": "x-y", "opacity": 0.8, "softness": 0.1}},
          {"object_movie": "om/manifest.json", "srf": "floor"}
        ],
        "close_ups": [
          {"id": "poster", "image": "close.png", "image_points": [[0, 0], [99, 0], [99, 79], [0, 79]],
           "view": {"pan": 10, "tilt": 5, "fov_y": 40, "width": 320, "height": 240},
           "view_points": [[100, 80], [200, 82], [198, 160], [102, 158]]}
        ],
        "hop": {"close_up": "poster", "progress": 0.25}
      }
    })");
  }

  fs::path dir_;
};

void expect_point(const glm::dvec2& p, double x, double y) {
  EXPECT_DOUBLE_EQ(p.x, x);
  EXPECT_DOUBLE_EQ(p.y, y);
}

TEST_F(AugmentedScene, GoodSceneLoadsEveryField) {
  const Scene s = parse(good());
  EXPECT_EQ(s.mode, pv::ProjectionMode::Augmented);
  EXPECT_TRUE(s.meshes.empty());
  EXPECT_TRUE(s.lights.empty());
  const pv::AugmentedScene& a = s.augmented;
  EXPECT_EQ(a.panorama, in_dir("pano.exr"));
  EXPECT_FALSE(a.cylindrical);
  EXPECT_DOUBLE_EQ(a.exposure, 1.5);
  EXPECT_DOUBLE_EQ(a.view.pan, 20.0);
  EXPECT_DOUBLE_EQ(a.view.tilt, -35.0);
  EXPECT_DOUBLE_EQ(a.view.fov_y, 50.0);
  EXPECT_DOUBLE_EQ(a.view.focal_px, 0.0);
  EXPECT_EQ(a.view.width, 320);  // the output's
  EXPECT_EQ(a.view.height, 240);

  ASSERT_EQ(a.srfs.size(), 2u);
  const SrfSpec& floor = a.srfs[0];
  EXPECT_EQ(floor.id, "floor");
  EXPECT_DOUBLE_EQ(floor.view.pan, 20.0);
  EXPECT_DOUBLE_EQ(floor.view.tilt, -30.0);
  EXPECT_DOUBLE_EQ(floor.view.fov_y, 60.0);
  EXPECT_EQ(floor.view.width, 640);
  EXPECT_EQ(floor.view.height, 480);
  expect_point(floor.points[0], 320, 300);
  expect_point(floor.points[1], 420, 310);
  expect_point(floor.points[2], 250, 320);
  expect_point(floor.points[3], 322, 200);
  EXPECT_TRUE(floor.left_handed);
  const SrfSpec& desk = a.srfs[1];
  EXPECT_EQ(desk.id, "desk");
  EXPECT_DOUBLE_EQ(desk.view.focal_px, 500.0);
  EXPECT_DOUBLE_EQ(desk.view.fov_y, 60.0);  // the default, replaced by focal_px
  expect_point(desk.points[0], 536.5, 272.5);
  expect_point(desk.points[3], 564, 162.5);
  EXPECT_FALSE(desk.left_handed);  // right-handed unless asked

  ASSERT_EQ(a.placements.size(), 2u);
  const OmPlacement& p = a.placements[0];
  EXPECT_EQ(p.object_movie, in_dir("om"));
  EXPECT_EQ(p.srf, 1);
  expect_point(p.position, 150, 120);
  EXPECT_DOUBLE_EQ(p.scale, 40.0);
  EXPECT_DOUBLE_EQ(p.yaw, 35.0);
  const glm::dvec3 x = p.rotation * glm::dvec3(1, 0, 0);  // 90 degrees about z: x goes to y
  EXPECT_NEAR(x.x, 0.0, 1e-6);
  EXPECT_NEAR(x.y, 1.0, 1e-6);
  EXPECT_NEAR(x.z, 0.0, 1e-6);
  EXPECT_TRUE(p.has_base_z);
  EXPECT_DOUBLE_EQ(p.base_z, -1.0);
  EXPECT_EQ(p.views, OmViewChoice::Nearest);
  EXPECT_TRUE(p.shadow.enabled);
  EXPECT_NEAR(p.shadow.light.x, 0.6, 1e-6);  // [3, 0, 4] normalised
  EXPECT_NEAR(p.shadow.light.y, 0.0, 1e-6);
  EXPECT_NEAR(p.shadow.light.z, 0.8, 1e-6);
  EXPECT_EQ(p.shadow.plane, ShadowPlane::XY);
  EXPECT_DOUBLE_EQ(p.shadow.opacity, 0.8);
  EXPECT_DOUBLE_EQ(p.shadow.softness, 0.1);
  // The second: the OM named by its manifest, every other field its default.
  const OmPlacement& q = a.placements[1];
  EXPECT_EQ(q.object_movie, in_dir("om"));
  EXPECT_EQ(q.srf, 0);
  expect_point(q.position, 0, 0);
  EXPECT_DOUBLE_EQ(q.scale, 1.0);
  EXPECT_DOUBLE_EQ(q.yaw, 0.0);
  EXPECT_EQ(q.rotation, glm::dmat3(1.0));
  EXPECT_FALSE(q.has_base_z);
  EXPECT_EQ(q.views, OmViewChoice::Morph);
  EXPECT_FALSE(q.shadow.enabled);

  ASSERT_EQ(a.close_ups.size(), 1u);
  const CloseUpSpec& c = a.close_ups[0];
  EXPECT_EQ(c.id, "poster");
  EXPECT_EQ(c.image, in_dir("close.png"));
  expect_point(c.image_points[1], 99, 0);
  expect_point(c.image_points[2], 99, 79);
  EXPECT_DOUBLE_EQ(c.view.pan, 10.0);
  EXPECT_DOUBLE_EQ(c.view.tilt, 5.0);
  EXPECT_DOUBLE_EQ(c.view.fov_y, 40.0);
  EXPECT_EQ(c.view.width, 320);
  EXPECT_EQ(c.view.height, 240);
  expect_point(c.view_points[0], 100, 80);
  expect_point(c.view_points[3], 102, 158);
  EXPECT_EQ(a.hop.close_up, 0);
  EXPECT_DOUBLE_EQ(a.hop.progress, 0.25);
}

TEST_F(AugmentedScene, ObjectMovieAsFolderOrManifestResolvesToTheFolder) {
  for (const char* given : {"om", "om/", "./om", "om/manifest.json", "./om/manifest.json"}) {
    const Scene s = parse(with("/placements/0/object_movie", given));
    EXPECT_EQ(s.augmented.placements[0].object_movie, in_dir("om")) << given;
  }
  const Scene s = parse(with("/placements/0/object_movie", (dir_ / "om" / "manifest.json").string()));
  EXPECT_EQ(s.augmented.placements[0].object_movie, in_dir("om")) << "an absolute path";
}

TEST_F(AugmentedScene, ShadowOnTheYzPlane) {
  Json scene = with("/placements/0/shadow/plane", "y-z");
  scene[Json::json_pointer("/augmented_panorama/placements/0/shadow/light")] = {2, 0, 0};
  const ShadowSpec s = parse(scene).augmented.placements[0].shadow;  // a copy: the scene is a temporary
  EXPECT_EQ(s.plane, ShadowPlane::YZ);
  EXPECT_NEAR(s.light.x, 1.0, 1e-6);
  scene = with("/placements/0/shadow/plane", "x-z");
  scene[Json::json_pointer("/augmented_panorama/placements/0/shadow/light")] = {0, 1, 1};
  EXPECT_EQ(parse(scene).augmented.placements[0].shadow.plane, ShadowPlane::XZ);
}

TEST_F(AugmentedScene, ExcludesMeshesAndCameras) {
  Json scene = good();
  scene["meshes"] = Json::parse(R"([{"procedural": "sphere"}])");
  expect_rejected(scene, "/meshes", "cannot be combined with \"augmented_panorama\"");
  scene = good();
  scene["camera"] = Json::parse(R"({"fov_y": 45})");
  expect_rejected(scene, "/camera", "cannot be combined with \"augmented_panorama\"");
}

TEST_F(AugmentedScene, WithoutEitherMeshesAreExpected) {
  expect_rejected(Json::parse(R"({"output": {"width": 64, "height": 48}})"), "/meshes",
                  "expected an array of at least one mesh (or an \"augmented_panorama\")");
}

TEST_F(AugmentedScene, MissingFiles) {
  expect_rejected(with("/panorama", "missing.exr"), "/augmented_panorama/panorama",
                  "file not found: " + in_dir("missing.exr"));
  expect_rejected(without("", "panorama"), "/augmented_panorama/panorama", "is missing; expected");
  expect_rejected(with("/close_ups/0/image", "gone.png"), "/augmented_panorama/close_ups/0/image",
                  "file not found: " + in_dir("gone.png"));
  expect_rejected(with("/placements/1/object_movie", "no_om"), "/augmented_panorama/placements/1/object_movie",
                  "file or folder not found: " + in_dir("no_om"));
  // Absent or empty, the path would be the scene's own folder, which exists.
  expect_rejected(without("/placements/1", "object_movie"), "/augmented_panorama/placements/1/object_movie",
                  "is missing; expected");
  expect_rejected(with("/placements/1/object_movie", ""), "/augmented_panorama/placements/1/object_movie",
                  "is empty; expected");
}

TEST_F(AugmentedScene, Views) {
  expect_rejected(without("", "view"), "/augmented_panorama/view", "is missing; expected a view");
  expect_rejected(without("/srfs/1", "view"), "/augmented_panorama/srfs/1/view", "is missing; expected a view");
  expect_rejected(without("/srfs/0/view", "width"), "/augmented_panorama/srfs/0/view/width",
                  "is missing; expected the size the points were clicked at");
  expect_rejected(without("/srfs/0/view", "height"), "/augmented_panorama/srfs/0/view/height",
                  "is missing; expected the size the points were clicked at");
  expect_rejected(without("/close_ups/0/view", "height"), "/augmented_panorama/close_ups/0/view/height",
                  "is missing; expected the size the points were clicked at");
  expect_rejected(with("/view/focal_px", 800), "/augmented_panorama/view/focal_px", "cannot be combined with fov_y");
  expect_rejected(with("/srfs/0/view/focal_px", 800), "/augmented_panorama/srfs/0/view/focal_px",
                  "cannot be combined with fov_y");
  expect_rejected(with("/view/tilt", 95), "/augmented_panorama/view/tilt", "expected degrees in [-90, 90]");
  expect_rejected(with("/view/fov_y", 180), "/augmented_panorama/view/fov_y", "expected degrees in (0, 180)");
  expect_rejected(with("/srfs/1/view/focal_px", 0), "/augmented_panorama/srfs/1/view/focal_px", "> 0");
  expect_rejected(with("/srfs/1/view/focal_px", -5), "/augmented_panorama/srfs/1/view/focal_px", "> 0");
  // The browsing view's size is the output's.
  expect_rejected(with("/view/width", 640), "/augmented_panorama/view/width", "unknown key");
}

TEST_F(AugmentedScene, SrfPoints) {
  expect_rejected(with("/srfs/0/points", Json::parse("[[1, 2], [3, 4], [5, 6]]")), "/augmented_panorama/srfs/0/points",
                  "expected four points [[x, y], ...] in pixels");
  expect_rejected(without("/srfs/0", "points"), "/augmented_panorama/srfs/0/points", "expected four points");
  expect_rejected(with("/srfs/0/points/2", Json::parse("[1, 2, 3]")), "/augmented_panorama/srfs/0/points/2",
                  "expected a point [x, y] in pixels");
  expect_rejected(with("/srfs/0/points/2", "320,240"), "/augmented_panorama/srfs/0/points/2",
                  "expected a point [x, y] in pixels");
  expect_rejected(with("/srfs/1/points/1", Json::parse("[700, 10]")), "/augmented_panorama/srfs/1/points/1",
                  "is outside the 640x480 view; expected pixels inside it");
  expect_rejected(with("/srfs/1/points/3", Json::parse("[10, -3]")), "/augmented_panorama/srfs/1/points/3",
                  "is outside the 640x480 view");
  expect_rejected(with("/close_ups/0/view_points/0", Json::parse("[321, 10]")),
                  "/augmented_panorama/close_ups/0/view_points/0", "is outside the 320x240 view");
  expect_rejected(with("/srfs/0/solution", "left_handd"), "/augmented_panorama/srfs/0/solution",
                  "expected one of right_handed | left_handed (did you mean \"left_handed\"?)");
}

TEST_F(AugmentedScene, SrfIds) {
  expect_rejected(with("/srfs/1/id", "floor"), "/augmented_panorama/srfs/1/id",
                  "\"floor\" is used twice; expected unique ids");
  expect_rejected(without("/srfs/1", "id"), "/augmented_panorama/srfs/1/id", "is missing");
  expect_rejected(with("/placements/0/srf", "flor"), "/augmented_panorama/placements/0/srf",
                  "\"flor\" names no SRF of /augmented_panorama/srfs (did you mean \"floor\"?); expected one of: "
                  "floor, desk");
  expect_rejected(with("/placements/0/srf", "table"), "/augmented_panorama/placements/0/srf",
                  "\"table\" names no SRF of /augmented_panorama/srfs; expected one of: floor, desk");
  expect_rejected(without("/placements/0", "srf"), "/augmented_panorama/placements/0/srf",
                  "is missing; expected one of: floor, desk");
}

TEST_F(AugmentedScene, Placements) {
  expect_rejected(with("/placements/0/scale", 0), "/augmented_panorama/placements/0/scale",
                  "expected SRF units per object-movie unit > 0");
  expect_rejected(with("/placements/1/scale", -2), "/augmented_panorama/placements/1/scale", "> 0");
  expect_rejected(with("/placements/0/views", "closest"), "/augmented_panorama/placements/0/views",
                  "is \"closest\"; expected one of morph | nearest");
  expect_rejected(with("/placements/0/position", Json::parse("[1, 2, 3]")), "/augmented_panorama/placements/0/position",
                  "expected an array of 2 numbers");
  expect_rejected(with("/placements/0/rotation/axis", Json::parse("[0, 0, 0]")),
                  "/augmented_panorama/placements/0/rotation/axis", "is the zero vector");
}

TEST_F(AugmentedScene, Shadows) {
  const std::string at = "/augmented_panorama/placements/0/shadow";
  expect_rejected(with("/placements/0/shadow/light", Json::parse("[0, 0, 0]")), at + "/light",
                  "is the zero vector; expected a direction towards the light");
  expect_rejected(with("/placements/0/shadow/light", Json::parse("[1, 0.01, 0]")), at + "/light",
                  "is nearly parallel to the x-y plane; expected a light that casts onto it");
  Json yz = with("/placements/0/shadow/plane", "y-z");
  yz[Json::json_pointer("/augmented_panorama/placements/0/shadow/light")] = {0, 0.3, 1};
  expect_rejected(yz, at + "/light", "is nearly parallel to the y-z plane");
  expect_rejected(with("/placements/0/shadow/opacity", 1.5), at + "/opacity", "expected a value in [0, 1]");
  expect_rejected(with("/placements/0/shadow/opacity", -0.1), at + "/opacity", "expected a value in [0, 1]");
  expect_rejected(with("/placements/0/shadow/softness", 0.6), at + "/softness", "[0, 0.5]");
  expect_rejected(with("/placements/0/shadow/plane", "xy"), at + "/plane", "expected one of x-y | y-z | x-z");
}

TEST_F(AugmentedScene, Hop) {
  expect_rejected(with("/hop/close_up", "postr"), "/augmented_panorama/hop/close_up",
                  "\"postr\" names no close-up of /augmented_panorama/close_ups (did you mean \"poster\"?); expected "
                  "one of: poster");
  expect_rejected(with("/hop/progress", 1.5), "/augmented_panorama/hop/progress",
                  "is 1.500000; expected a value in [0, 1]");
  expect_rejected(with("/hop/progress", -0.5), "/augmented_panorama/hop/progress", "expected a value in [0, 1]");
  expect_rejected(without("/hop", "close_up"), "/augmented_panorama/hop/close_up",
                  "is missing; expected one of: poster");
  expect_rejected(without("", "close_ups"), "/augmented_panorama/hop/close_up",
                  "names no close-up of /augmented_panorama/close_ups; there are none");
}

TEST_F(AugmentedScene, UnknownKeysSuggestTheNearest) {
  expect_rejected(with("/placements/0/positon", Json::parse("[1, 2]")), "/augmented_panorama/placements/0/positon",
                  "unknown key; did you mean \"position\"?");
  expect_rejected(with("/exposre", 1), "/augmented_panorama/exposre", "did you mean \"exposure\"?");
  expect_rejected(with("/srfs/0/view/pann", 1), "/augmented_panorama/srfs/0/view/pann", "did you mean \"pan\"?");
  expect_rejected(with("/placements/0/shadow/opcity", 1), "/augmented_panorama/placements/0/shadow/opcity",
                  "did you mean \"opacity\"?");
  expect_rejected(with("/close_ups/0/view_point", 1), "/augmented_panorama/close_ups/0/view_point",
                  "did you mean \"view_points\"?");
  expect_rejected(with("/hop/progres", 1), "/augmented_panorama/hop/progres", "did you mean \"progress\"?");
  expect_rejected(with("/srfs/1/soluton", "left_handed"), "/augmented_panorama/srfs/1/soluton",
                  "did you mean \"solution\"?");
}

}  // namespace
}  // namespace pv
