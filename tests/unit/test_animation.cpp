// Animation tracks, orbits and overrides: known interpolated values, slerp's short path, the
// precedence of -D, sweeps and tracks, and errors that name the value's source.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "input_error.h"
#include "scene/animation.h"
#include "scene/scene_source.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using pv_test::input_error;

const char* kScene = R"({
  "output": {"width": 32, "height": 24},
  "camera": {"eye": [0, 0, 4], "center": [0, 0, 0], "fov_y": 40},
  "meshes": [{"procedural": "box", "transform": {"rotate": {"axis": [0, 1, 0], "degrees": 0}}}],
  "animation": {"tracks": [
    {"target": "/camera/fov_y", "keys": [{"frame": 0, "value": 30}, {"frame": 10, "value": 50}]},
    {"target": "/output/background", "interpolation": "step",
     "keys": [{"frame": 0, "value": [0, 0, 0, 1]}, {"frame": 5, "value": [1, 1, 1, 1]}]}
  ]}
})";

class AnimationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("polyview_anim_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& text) {
    const fs::path p = dir_ / "scene.json";
    std::ofstream(p) << text;
    return p.string();
  }
  fs::path dir_;
};

TEST(Interpolate, NumbersVectorsIntegersAndSteps) {
  using pv::Interpolation;
  EXPECT_DOUBLE_EQ(pv::interpolate_values(10.0, 20.0, 0.25, Interpolation::Linear).get<double>(), 12.5);
  EXPECT_EQ(pv::interpolate_values(json::parse("[0, 2]"), json::parse("[4, 6]"), 0.5, Interpolation::Linear),
            json::parse("[2, 4]"));
  // Integer keys ("fov_y": 30) still move smoothly; values that must be whole need "step".
  EXPECT_DOUBLE_EQ(pv::interpolate_values(4, 8, 0.4, Interpolation::Linear).get<double>(), 5.6);
  EXPECT_EQ(pv::interpolate_values("camera", "points", 0.9, Interpolation::Linear), "camera");  // strings step
  EXPECT_EQ(pv::interpolate_values(1.0, 2.0, 0.9, Interpolation::Step), 1.0);
}

TEST(Interpolate, RotationsTakeTheShortPath) {
  const json a = {{"axis", {0, 1, 0}}, {"degrees", 350}}, b = {{"axis", {0, 1, 0}}, {"degrees", 10}};
  const json mid = pv::interpolate_values(a, b, 0.5, pv::Interpolation::Linear);
  EXPECT_NEAR(mid["degrees"].get<double>(), 0.0, 1e-3) << mid.dump();  // through 0, not 180
  const json quarter = pv::interpolate_values(a, b, 0.25, pv::Interpolation::Linear);
  EXPECT_NEAR(std::abs(quarter["degrees"].get<double>()), 5.0, 1e-3) << quarter.dump();
  const json half_turn = pv::interpolate_values({{"axis", {1, 0, 0}}, {"degrees", 0}},
                                                {{"axis", {1, 0, 0}}, {"degrees", 90}}, 0.5, pv::Interpolation::Linear);
  EXPECT_NEAR(half_turn["degrees"].get<double>(), 45.0, 1e-3);
  EXPECT_NEAR(half_turn["axis"][0].get<double>(), 1.0, 1e-5);
}

TEST(Interpolate, CamerasTurnAboutTheirLookAtPoint) {
  const json a = {{"eye", {0, 0, 4}}, {"center", {0, 0, 0}}, {"fov_y", 30}};
  const json b = {{"eye", {4, 0, 0}}, {"center", {0, 0, 0}}, {"fov_y", 50}};
  const json mid = pv::interpolate_values(a, b, 0.5, pv::Interpolation::Linear);
  // Slerp keeps the distance to the look-at point: the eye is on the circle, at 45 degrees.
  const double s = 4.0 / std::sqrt(2.0);
  EXPECT_NEAR(mid["eye"][0].get<double>(), s, 1e-4) << mid.dump();
  EXPECT_NEAR(mid["eye"][2].get<double>(), s, 1e-4);
  EXPECT_NEAR(mid["up"][1].get<double>(), 1.0, 1e-5);
  EXPECT_DOUBLE_EQ(mid["fov_y"].get<double>(), 40.0);
}

TEST_F(AnimationTest, TracksGiveTheirValuesAtEachFrame) {
  const pv::SceneSource source = pv::load_scene_source(write(kScene), {});
  EXPECT_EQ(source.animation.start, 0);
  EXPECT_EQ(source.animation.end, 10);
  EXPECT_FLOAT_EQ(pv::frame_scene(source, 0).camera.fov_y, 30.0f);
  EXPECT_FLOAT_EQ(pv::frame_scene(source, 5).camera.fov_y, 40.0f);
  EXPECT_FLOAT_EQ(pv::frame_scene(source, 10).camera.fov_y, 50.0f);
  EXPECT_FLOAT_EQ(pv::frame_scene(source, 4).output.background.r, 0.0f);  // step: held until frame 5
  EXPECT_FLOAT_EQ(pv::frame_scene(source, 5).output.background.r, 1.0f);
  EXPECT_NE(pv::frame_scene(source, 4).hash, pv::frame_scene(source, 6).hash);
}

TEST_F(AnimationTest, SmoothEasesInAndOut) {
  std::string text = kScene;
  text.replace(text.find("\"keys\": [{\"frame\": 0, \"value\": 30}"), 8, "\"interpolation\": \"smooth\", \"keys\": ");
  const pv::SceneSource source = pv::load_scene_source(write(text), {});
  EXPECT_NEAR(pv::frame_scene(source, 1).camera.fov_y, 30.0f + 20.0f * 0.028f, 1e-4);  // 3t^2 - 2t^3 at t = 0.1
  EXPECT_FLOAT_EQ(pv::frame_scene(source, 5).camera.fov_y, 40.0f);
}

TEST_F(AnimationTest, OrbitsTurnTheCamera) {
  const pv::SceneSource source = pv::load_scene_source(write(R"({
    "camera": {"eye": [0, 0, 4], "center": [0, 0, 0]},
    "meshes": [{"procedural": "box"}],
    "animation": {"start": 0, "end": 4, "orbits": [{"camera": "/camera", "degrees": 360}]}})"),
                                                       {});
  const glm::vec3 quarter = pv::frame_scene(source, 1).camera.eye;  // 90 degrees about +y: +z -> +x
  EXPECT_NEAR(quarter.x, 4.0f, 1e-5);
  EXPECT_NEAR(quarter.z, 0.0f, 1e-5);
  const glm::vec3 full = pv::frame_scene(source, 4).camera.eye;
  EXPECT_NEAR(full.z, 4.0f, 1e-5);
}

TEST_F(AnimationTest, FramesOutsideTheRangeAreErrors) {
  const pv::SceneSource source = pv::load_scene_source(write(kScene), {});
  EXPECT_NE(input_error([&] { pv::frame_scene(source, 11); }).find("frame 11 is outside the animation's range 0-10"),
            std::string::npos);
}

TEST_F(AnimationTest, BadTracksAreLocated) {
  const std::string scene = write(R"({"meshes": [{"procedural": "box"}], "animation": {"tracks": [
      {"target": "/camera/fov_y", "keys": [{"frame": 0, "value": 30}]}]}})");
  EXPECT_NE(input_error([&] {
              pv::load_scene_source(scene, {});
            }).find("/animation/tracks/0/target: \"/camera/fov_y\" points to nothing"),
            std::string::npos);
  const std::string file = write(R"({"meshes": [{"procedural": "box"}], "animation": {"tracks": [
      {"target": "/meshes/0/procedural", "keys": [{"frame": 0, "value": "sphere"}]}]}})");
  EXPECT_NE(input_error([&] { pv::load_scene_source(file, {}); }).find("cannot be animated"), std::string::npos);
  const std::string order = write(R"({"camera": {}, "meshes": [{"procedural": "box"}], "animation": {"tracks": [
      {"target": "/camera/fov_y", "keys": [{"frame": 3, "value": 30}, {"frame": 3, "value": 40}]}]}})");
  EXPECT_NE(input_error([&] { pv::load_scene_source(order, {}); }).find("/animation/tracks/0/keys/1/frame"),
            std::string::npos);
}

TEST_F(AnimationTest, ValidationErrorsNameTheTrackAndFrame) {
  std::string text = kScene;
  text.replace(text.find("\"value\": 50"), 11, "\"value\": 500");
  const pv::SceneSource source = pv::load_scene_source(write(text), {});
  EXPECT_EQ(input_error([&] { pv::frame_scene(source, 0); }), "");
  const std::string message = input_error([&] { pv::frame_scene(source, 9); });
  EXPECT_NE(message.find("/camera/fov_y: is "), std::string::npos) << message;
  EXPECT_NE(message.find("(animated by /animation/tracks/0 at frame 9)"), std::string::npos) << message;
}

TEST_F(AnimationTest, OverridesApplyInOrderAndNameThemselves) {
  const std::string scene = write(R"({"camera": {"fov_y": 20}, "meshes": [{"procedural": "box"}]})");
  const auto d = [](const std::string& text) { return pv::parse_override(text); };
  EXPECT_FLOAT_EQ(pv::frame_scene(pv::load_scene_source(scene, {d("/camera/fov_y=35")}), 0).camera.fov_y, 35.0f);
  EXPECT_FLOAT_EQ(
      pv::frame_scene(pv::load_scene_source(scene, {d("/camera/fov_y=35"), d("/camera/fov_y=45")}), 0).camera.fov_y,
      45.0f);
  EXPECT_EQ(d("/meshes/0/procedural=sphere").value, "sphere");  // not JSON: a string
  const std::string wrong_type =
      input_error([&] { pv::frame_scene(pv::load_scene_source(scene, {d("/camera/fov_y=wide")}), 0); });
  EXPECT_NE(wrong_type.find("/camera/fov_y: is a string; expected a number (set by -D /camera/fov_y=wide)"),
            std::string::npos)
      << wrong_type;
  const std::string nothing = input_error([&] { pv::load_scene_source(scene, {d("/cameras/0/fov_y=3")}); });
  EXPECT_NE(nothing.find(
                "/cameras/0/fov_y: points to nothing: /cameras/0 is not in the scene (set by -D /cameras/0/fov_y=3)"),
            std::string::npos)
      << nothing;
  const std::string unknown =
      input_error([&] { pv::frame_scene(pv::load_scene_source(scene, {d("/camera/fovy=3")}), 0); });
  EXPECT_NE(unknown.find("fov_y"), std::string::npos) << "suggests the nearest key: " << unknown;
  EXPECT_NE(unknown.find("(set by -D /camera/fovy=3)"), std::string::npos) << unknown;
  EXPECT_NE(input_error([&] { d("camera/fov_y=3"); }).find("not a JSON pointer"), std::string::npos);
  EXPECT_NE(input_error([&] { d("/camera/fov_y"); }).find("no '='"), std::string::npos);
}

TEST_F(AnimationTest, AValueSetTwiceWaysIsAnError) {
  const std::string scene = write(kScene);
  const std::string tracked =
      input_error([&] { pv::load_scene_source(scene, {pv::parse_override("/camera/fov_y=35")}); });
  EXPECT_NE(tracked.find("is animated by /animation/tracks/0"), std::string::npos) << tracked;
  const pv::SceneSource d = pv::load_scene_source(scene, {pv::parse_override("/camera/eye=[0,0,6]")});
  const std::string swept =
      input_error([&] { pv::with_overrides(d, {pv::parse_override("/camera/eye=[1,0,6]", "--sweep")}); });
  EXPECT_NE(swept.find("set the same value"), std::string::npos) << swept;
  // Overriding a track's own keys is fine: the track then animates the new values.
  const pv::SceneSource keys =
      pv::load_scene_source(scene, {pv::parse_override("/animation/tracks/0/keys/1/value=70")});
  EXPECT_FLOAT_EQ(pv::frame_scene(keys, 10).camera.fov_y, 70.0f);
}

}  // namespace
