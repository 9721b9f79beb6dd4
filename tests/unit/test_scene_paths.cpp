// Paths a scene, an override or a sweep gives: no control characters (a NUL wrote
// "victim.txt\u0000.png" to victim.txt past the .png check), refused with their JSON pointer on one
// line; and a JSON number too large for a double located by line and column.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "batch/output_pattern.h"
#include "batch/sweep.h"
#include "core/error.h"
#include "scene/animation.h"
#include "scene/json_fields.h"
#include "scene/scene.h"
#include "scene/scene_source.h"

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// The InputError of f(), or a failure.
template <typename F>
pv::InputError error_of(F f) {
  try {
    f();
  } catch (const pv::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return pv::InputError("", "", "");
}

pv::Scene parse(const Json& document) { return pv::parse_scene(document, "scene.json", POLYVIEW_SOURCE_DIR); }

Json with_output_path(const std::string& path) {
  return {{"output", {{"path", path}}}, {"meshes", {{{"procedural", "sphere"}}}}};
}

TEST(ScenePaths, ControlCharactersInTheOutputPathAreRefused) {
  const std::string bad_paths[] = {std::string("victim.txt\0.png", 15), "out/a\nb.png", "x\x1f.exr", "x\x7f.png"};
  for (const std::string& bad : bad_paths) {
    const pv::InputError e = error_of([&] { parse(with_output_path(bad)); });
    EXPECT_EQ(e.where(), "/output/path");
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_EQ(what.find('\0'), std::string::npos);
    EXPECT_NE(what.find("; expected a path without control characters"), std::string::npos) << what;
  }
  const pv::InputError e = error_of([&] { parse(with_output_path(std::string("victim.txt\0.png", 15))); });
  EXPECT_EQ(std::string(e.what()),
            "scene.json: /output/path: \"victim.txt\\u0000.png\" has the control character \\u0000 at byte 10; "
            "expected a path without control characters (U+0000-U+001F, U+007F)");
  EXPECT_NO_THROW(parse(with_output_path("out/caf\xc3\xa9 #### .png")));  // UTF-8 and spaces are fine
}

TEST(ScenePaths, ControlCharactersInInputPathsAreRefused) {
  const Json mesh = {{"meshes", {{{"file", std::string("tests/bad_inputs/meshes/tetra_good.ply\0.x", 41)}}}}};
  const pv::InputError e = error_of([&] { parse(mesh); });
  EXPECT_EQ(e.where(), "/meshes/0/file");
  EXPECT_NE(std::string(e.what()).find("tetra_good.ply\\u0000.x"), std::string::npos) << e.what();
  // A ${VAR} that brings one.
  ::setenv("PV_TEST_BAD_PATH", "a\nb", 1);
  const pv::InputError from_env = error_of([&] { parse({{"meshes", {{{"file", "${PV_TEST_BAD_PATH}.ply"}}}}}); });
  EXPECT_EQ(from_env.where(), "/meshes/0/file");
  EXPECT_NE(std::string(from_env.what()).find("a\\nb.ply"), std::string::npos) << from_env.what();
}

TEST(ScenePaths, OverridesAndSweepValuesAreCheckedWhereTheyAreRead) {
  const fs::path scene = fs::temp_directory_path() / ("pv_scene_paths_" + std::to_string(::getpid()) + ".json");
  std::ofstream(scene) << with_output_path("out/f.png").dump();
  const pv::ValueOverride o = pv::parse_override(R"(/output/path="victim.txt\u0000.png")");
  ASSERT_EQ(o.value.get<std::string>().size(), 15u);
  const pv::SceneSource source = pv::load_scene_source(scene, {o});
  const pv::InputError e = error_of([&] { pv::frame_scene(source, 0); });
  EXPECT_EQ(e.where(), "/output/path");
  EXPECT_NE(std::string(e.what()).find("(set by -D /output/path=\"victim.txt\\u0000.png\")"), std::string::npos)
      << e.what();
  fs::remove(scene);
  // -o and a name made from a sweep value.
  pv::OutputSettings output;
  output.path = "out/a\tb.png";
  EXPECT_EQ(error_of([&] { pv::check_output_path(output, false, "-o", ""); }).file(), "-o");
  const pv::InputError named = error_of([&] {
    pv::expand_output_pattern("out/{id}.png", {0, "scene", {{"id", std::string("a\0b", 3)}}}, "-o");
  });
  EXPECT_EQ(named.where(), "-o");
  EXPECT_NE(std::string(named.what()).find("out/a\\u0000b.png"), std::string::npos) << named.what();
}

// A sweep's values are JSON: an escape inside a string stays one ("\u0000" was split into "\\" and
// "0000", so the value was the text "b\0000.png", not a NUL).
TEST(ScenePaths, SweepValuesKeepTheirEscapes) {
  const pv::Sweep sweep = pv::parse_sweep(R"(/output/path="b\u0000.png","c\\d,e","f\"g")");
  ASSERT_EQ(sweep.values.size(), 3u);
  EXPECT_EQ(sweep.values[0].value, std::string("b\0.png", 6));
  EXPECT_EQ(sweep.values[1].value, "c\\d,e");
  EXPECT_EQ(sweep.values[2].value, "f\"g");
}

// A track a later one overwrites (its target, or one containing it) is not evaluated: 10,000 tracks
// on one value cost one per frame. The frame's document is what evaluating them all gave.
TEST(ScenePaths, OverwrittenTracksAreNotEvaluated) {
  const Json document = Json::parse(R"({"camera": {"eye": [0, 0, 4], "center": [0, 0, 0], "fov_y": 40},
    "animation": {"tracks": [
      {"target": "/camera/fov_y", "keys": [{"frame": 0, "value": 30}, {"frame": 10, "value": 50}]},
      {"target": "/camera", "keys": [{"frame": 0, "value": {"eye": [0, 0, 5], "center": [0, 0, 0], "fov_y": 20}}]},
      {"target": "/camera/fov_y", "keys": [{"frame": 0, "value": 60}, {"frame": 10, "value": 70}]},
      {"target": "/camera/fov_y", "keys": [{"frame": 0, "value": 25}, {"frame": 10, "value": 35}]},
      {"target": "/camera/eye/0", "keys": [{"frame": 0, "value": 1}]}]}})");
  const pv::Animation animation = pv::read_animation(document, "scene.json");
  std::vector<bool> overwritten;
  for (const pv::Track& t : animation.tracks) overwritten.push_back(t.overwritten);
  EXPECT_EQ(overwritten, (std::vector<bool>{true, false, true, false, false}));
  const Json frame = pv::animate_document(document, animation, 5, "scene.json");
  EXPECT_EQ(frame["camera"]["fov_y"], 30.0);
  EXPECT_EQ(frame["camera"]["eye"], Json::parse("[1, 0, 5]"));
  EXPECT_FALSE(frame.contains("animation"));
}

TEST(ScenePaths, AnOverflowingNumberIsLocated) {
  const fs::path path = fs::temp_directory_path() / ("pv_overflow_" + std::to_string(::getpid()) + ".json");
  std::ofstream(path)
      << "{\"meshes\": [{\"procedural\": \"sphere\"}],\n \"note\": \"1e400\", \"camera\": {\"fov_y\": -1e400}}";
  const pv::InputError e = error_of([&] { pv::read_json_file(path, "scene file"); });
  EXPECT_EQ(e.where(), "line 2, column 39");  // the number, not the string before it
  EXPECT_NE(std::string(e.what()).find("; expected a number within a double's range"), std::string::npos) << e.what();
  fs::remove(path);
}

TEST(ScenePaths, AFolderOrFifoGivenAsTheSceneSaysWhatItIs) {
  const fs::path dir = fs::temp_directory_path() / ("pv_scene_dir_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  EXPECT_EQ(std::string(error_of([&] { pv::read_json_file(dir, "scene file"); }).what()),
            dir.string() + ": is a directory; expected a regular file (the scene file)");
  fs::remove_all(dir);
}

}  // namespace
