// Scene loading and validation: every rule of the foundation issue rejects its bad input with a
// located message ("FILE: /json/pointer: what; expected"), and good scenes load with defaults.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "scene/json_fields.h"
#include "scene/scene.h"

namespace pv {
namespace {

const char* kMinimal = R"({"meshes": [{"procedural": "sphere"}]})";

Scene parse(const std::string& text) {
  return parse_scene(nlohmann::json::parse(text), "scene.json", POLYVIEW_SOURCE_DIR);
}

// Parses `text` expecting an InputError whose message starts with "scene.json: POINTER: " and
// contains `words`.
void expect_rejected(const std::string& text, const std::string& pointer, const std::string& words) {
  try {
    parse(text);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.where(), pointer) << what;
    EXPECT_EQ(what.rfind("scene.json: " + pointer + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(words), std::string::npos) << what;
  }
}

// The minimal scene with `field` (a JSON member text) added to the object at `section`.
std::string with(const std::string& section, const std::string& field) {
  return R"({"meshes": [{"procedural": "sphere"}], ")" + section + R"(": {)" + field + "}}";
}

TEST(Scene, MinimalSceneGetsDefaults) {
  const Scene s = parse(kMinimal);
  EXPECT_EQ(s.output.width, 640);
  EXPECT_EQ(s.output.height, 480);
  EXPECT_EQ(s.output.format, ImageFormat::Png);
  EXPECT_EQ(s.output.bit_depth, 8);
  EXPECT_FLOAT_EQ(s.camera.fov_y, 45.0f);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].type, LightType::Headlight);
  EXPECT_EQ(s.hash.size(), 16u);
}

TEST(Scene, HashIgnoresFormattingAndKeyOrder) {
  const Scene a = parse(R"({"meshes": [{"procedural": "sphere"}], "ambient": [0.1, 0.1, 0.1]})");
  const Scene b = parse(R"({ "ambient":[0.1,0.1,0.1],
                             "meshes":[ {"procedural":"sphere"} ] })");
  const Scene c = parse(R"({"meshes": [{"procedural": "sphere"}], "ambient": [0.2, 0.1, 0.1]})");
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_NE(a.hash, c.hash);
}

TEST(Scene, ExrFormatFromExtension) {
  const Scene s = parse(with("output", R"("path": "out/f_####.exr", "bit_depth": 32)"));
  EXPECT_EQ(s.output.format, ImageFormat::Exr);
  EXPECT_EQ(s.output.bit_depth, 32);
  EXPECT_EQ(parse(with("output", R"("path": "a.exr")")).output.bit_depth, 16);
}

TEST(Scene, TransformComposesTranslateRotateScale) {
  const Scene s = parse(R"({"meshes": [{"procedural": "box", "transform":
      {"translate": [1, 2, 3], "rotate": {"axis": [0, 0, 1], "degrees": 90}, "scale": 2}}]})");
  const glm::vec4 p = s.meshes[0].transform * glm::vec4(1, 0, 0, 1);
  EXPECT_NEAR(p.x, 1.0f, 1e-5f);
  EXPECT_NEAR(p.y, 4.0f, 1e-5f);
  EXPECT_NEAR(p.z, 3.0f, 1e-5f);
}

TEST(SceneRules, FovOutsideOpenInterval) {
  expect_rejected(with("camera", R"("fov_y": 0)"), "/camera/fov_y", "(0, 180)");
  expect_rejected(with("camera", R"("fov_y": 180)"), "/camera/fov_y", "(0, 180)");
  expect_rejected(with("camera", R"("fov_y": -5)"), "/camera/fov_y", "(0, 180)");
}

TEST(SceneRules, NearAndFar) {
  expect_rejected(with("camera", R"("near": 0)"), "/camera/near", "> 0");
  expect_rejected(with("camera", R"("near": -1)"), "/camera/near", "> 0");
  expect_rejected(with("camera", R"("near": 2, "far": 2)"), "/camera/far", "> near");
  expect_rejected(with("camera", R"("near": 2, "far": 1)"), "/camera/far", "> near");
}

TEST(SceneRules, UpVector) {
  expect_rejected(with("camera", R"("up": [0, 0, 0])"), "/camera/up", "zero vector");
  expect_rejected(with("camera", R"("eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 0, -2])"), "/camera/up",
                  "parallel to the view direction");
  expect_rejected(with("camera", R"("eye": [1, 1, 1], "center": [1, 1, 1])"), "/camera/center", "equals eye");
}

TEST(SceneRules, ImageSize) {
  expect_rejected(with("output", R"("width": 0)"), "/output/width", "[1, 16384]");
  expect_rejected(with("output", R"("height": 16385)"), "/output/height", "[1, 16384]");
  expect_rejected(with("output", R"("width": 100.5)"), "/output/width", "expected an integer");
  EXPECT_EQ(parse(with("output", R"("width": 16384, "height": 1)")).output.width, 16384);
}

TEST(SceneRules, NonFiniteNumbers) {
  // JSON text cannot say NaN, but documents built in code (overrides, sweeps) can hold one.
  for (double bad : {std::nan(""), double(INFINITY), -double(INFINITY)}) {
    nlohmann::json doc = nlohmann::json::parse(kMinimal);
    doc["camera"]["eye"] = {0.0, bad, 5.0};
    try {
      parse_scene(doc, "scene.json", ".");
      ADD_FAILURE() << "accepted a non-finite number";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), "/camera/eye/1");
      EXPECT_NE(std::string(e.what()).find("finite"), std::string::npos);
    }
  }
}

TEST(SceneFile, OverflowingNumberIsRejected) {
  // A huge exponent overflows the parser's double: a located error, not a crash.
  const auto path = std::filesystem::temp_directory_path() / "polyview_overflow.json";
  std::ofstream(path) << R"({"meshes": [{"procedural": "sphere"}], "camera": {"fov_y": 1e999}})";
  try {
    load_scene(path);
    ADD_FAILURE() << "accepted 1e999";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_NE(std::string(e.what()).find("invalid JSON"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(SceneRules, WrongTypes) {
  expect_rejected(with("camera", R"("fov_y": "wide")"), "/camera/fov_y", "is a string; expected a number");
  expect_rejected(with("camera", R"("eye": [0, 1])"), "/camera/eye", "expected an array of 3 numbers");
  expect_rejected(with("camera", R"("eye": [0, "1", 2])"), "/camera/eye/1", "expected a number");
  expect_rejected(R"({"meshes": {"procedural": "sphere"}})", "/meshes", "expected an array");
  expect_rejected(R"({"meshes": [{"procedural": "sphere"}], "output": [1]})", "/output", "expected an object");
  expect_rejected(R"([1, 2])", "/", "expected an object");
}

TEST(SceneRules, UnknownKeysSuggestNearest) {
  expect_rejected(with("camera", R"("fovy": 30)"), "/camera/fovy", "did you mean \"fov_y\"");
  expect_rejected(R"({"meshes": [{"procedural": "sphere", "colour": [1, 0, 0]}]})", "/meshes/0/colour",
                  "did you mean \"color\"");
  expect_rejected(R"({"mehses": [], "meshes": [{"procedural": "sphere"}]})", "/mehses", "did you mean \"meshes\"");
  expect_rejected(R"({"meshes": [{"procedural": "sphere"}], "zzzzzzzz": 1})", "/zzzzzzzz", "unknown key");
}

TEST(SceneRules, EnumsListTheirValues) {
  expect_rejected(R"({"meshes": [{"procedural": "spehre"}]})", "/meshes/0/procedural",
                  "expected one of sphere | box | helix | knotted_mug (did you mean \"sphere\"?)");
  expect_rejected(with("output", R"("format": "tiff")"), "/output/format", "png | exr");
}

// One table per enum, read by the typed choice (issue 19): the enum back, the names listed on error.
TEST(SceneRules, TypedChoiceReadsTheEnumsTable) {
  const pv::Json object = pv::Json::parse(R"({"type": "clip", "format": "exr", "bad": "fishy"})");
  pv::JsonFields f(object, "/w", "scene.json");
  EXPECT_EQ(f.choice<pv::WidgetKind>("type"), pv::WidgetKind::Clip);
  EXPECT_EQ(f.choice("format", pv::ImageFormat::Png), pv::ImageFormat::Exr);
  EXPECT_EQ(f.choice("absent", pv::LightType::Headlight), pv::LightType::Headlight);
  EXPECT_STREQ(pv::enum_name(pv::WidgetKind::Fisheye), "fisheye");
  try {
    f.choice<pv::WidgetKind>("bad");
    ADD_FAILURE() << "no error";
  } catch (const pv::InputError& e) {
    EXPECT_EQ(e.message().rfind("is \"fishy\"; expected one of unwrap | clip | fisheye", 0), 0u) << e.message();
  }
  EXPECT_THROW(f.choice<pv::WidgetKind>("missing"), pv::InputError);
}

TEST(SceneRules, MissingFile) {
  expect_rejected(R"({"meshes": [{"file": "no/such/mesh.ply"}]})", "/meshes/0/file", "file not found");
  expect_rejected(R"({"meshes": [{"file": "${POLYVIEW_SURELY_UNSET_VAR}/a.ply"}]})", "/meshes/0/file", "not set");
  expect_rejected(R"({"meshes": [{"file": "a.ply", "procedural": "box"}]})", "/meshes/0/procedural", "exactly one of");
  expect_rejected(R"({"meshes": []})", "/meshes", "at least one mesh");
}

TEST(SceneRules, OutputPathAndDepth) {
  expect_rejected(with("output", R"("path": "out/frame.jpg")"), "/output/path", ".png or .exr");
  expect_rejected(with("output", R"("path": "a.png", "format": "exr")"), "/output/format", "disagrees");
  expect_rejected(with("output", R"("path": "a.png", "bit_depth": 32)"), "/output/bit_depth", "8 or 16");
  expect_rejected(with("output", R"("path": "a.exr", "bit_depth": 8)"), "/output/bit_depth", "16 (half) or 32");
  expect_rejected(with("output", R"("samples": 0)"), "/output/samples", "[1, 64]");
}

TEST(SceneRules, LightsAndTransforms) {
  expect_rejected(R"({"meshes": [{"procedural": "sphere"}], "lights": [{"direction": [0, 0, 0]}]})",
                  "/lights/0/direction", "zero vector");
  expect_rejected(R"({"meshes": [{"procedural": "sphere"}], "lights": [{"type": "spot"}]})", "/lights/0/type",
                  "directional | headlight");
  expect_rejected(R"({"meshes": [{"procedural": "box", "transform": {"scale": [1, 0, 1]}}]})",
                  "/meshes/0/transform/scale", "zero factor");
  expect_rejected(R"({"meshes": [{"procedural": "box", "transform": {"matrix": [1, 2]}}]})",
                  "/meshes/0/transform/matrix", "16 numbers");
}

// A Singh scene with `cameras_text` as its "cameras" value and `extra` root members.
std::string singh(const std::string& cameras_text, const std::string& extra = "") {
  return R"({"meshes": [{"procedural": "sphere"}], "cameras": )" + cameras_text + extra + "}";
}

const char* kTwoCameras = R"([{"eye": [1, 0, 5], "base": 1, "positional": {"intensity": 2, "radius": 3, "decay": 2}},
                              {"eye": [-1, 0, 5], "directional": {"radius": 0.5}, "viewport": {"sx": -1, "z0": 0.2}}])";

TEST(SceneSingh, CamerasLoadWithInfluencesAndViewports) {
  const Scene s = parse(singh(kTwoCameras, R"(, "master": 1, "blend": "points")"));
  ASSERT_EQ(s.cameras.size(), 2u);
  EXPECT_EQ(s.master, 1);
  EXPECT_EQ(s.blend, BlendMode::Points);
  EXPECT_FLOAT_EQ(s.cameras[0].base, 1.0f);
  EXPECT_TRUE(s.cameras[0].positional.enabled);
  EXPECT_FLOAT_EQ(s.cameras[0].positional.radius, 3.0f);
  EXPECT_FALSE(s.cameras[0].directional.enabled);
  EXPECT_TRUE(s.cameras[1].directional.enabled);
  EXPECT_FLOAT_EQ(s.cameras[1].directional.intensity, 1.0f);
  EXPECT_FLOAT_EQ(s.cameras[1].viewport.sx, -1.0f);
  EXPECT_FLOAT_EQ(s.cameras[1].viewport.z0, 0.2f);
  EXPECT_FLOAT_EQ(s.camera.eye.x, -1.0f) << "the master camera is the scene's camera";
}

TEST(SceneSingh, BadCamerasAreRejectedWithTheirPointer) {
  expect_rejected(singh("[]"), "/cameras", "1 to 16");
  std::string seventeen = "[";
  for (int i = 0; i < 17; ++i) seventeen += std::string(i ? "," : "") + R"({"eye": [0, 0, 5]})";
  expect_rejected(singh(seventeen + "]"), "/cameras", "has 17 exploratory cameras; expected at most 16");
  expect_rejected(singh(R"([{"positional": {"radius": 0}}])"), "/cameras/0/positional/radius", "> 0");
  expect_rejected(singh(R"([{"directional": {"radius": -1}}])"), "/cameras/0/directional/radius", "> 0");
  expect_rejected(singh(R"([{"positional": {"intensity": -1}}])"), "/cameras/0/positional/intensity", ">= 0");
  expect_rejected(singh(R"([{"base": -0.5}])"), "/cameras/0/base", ">= 0");
  expect_rejected(singh(R"([{"viewport": {"sx": 0}}])"), "/cameras/0/viewport/sx", "non-zero");
  expect_rejected(singh(R"([{"fov_y": 190}])"), "/cameras/0/fov_y", "(0, 180)");
  expect_rejected(singh(R"([{"eye": [0, 0, 5], "radius": 2}])"), "/cameras/0/radius", "unknown key");
  expect_rejected(singh(kTwoCameras, R"(, "master": 2)"), "/master", "[0, 1]");
  expect_rejected(singh(kTwoCameras, R"(, "blend": "average")"), "/blend", "camera | points");
  expect_rejected(singh(kTwoCameras, R"(, "camera": {})"), "/cameras", "cannot be combined");
  expect_rejected(R"({"meshes": [{"procedural": "sphere"}], "master": 0})", "/master", "needs \"cameras\"");
}

TEST(SceneSingh, PaintedLightingAovsAndAdaptiveSubdivisionLoad) {
  const Scene s =
      parse(R"({"meshes": [{"procedural": "sphere", "subdivide_adaptive": {"tolerance": 0.25, "max_levels": 3}}],
    "output": {"path": "o.exr", "aovs": ["weights", "dominant"]}, "lighting": "blended",
    "cameras": [{"painted": {"intensity": 2, "attribute": "paint"}}, {"eye": [1, 0, 5]}]})");
  EXPECT_TRUE(s.cameras[0].painted.enabled);
  EXPECT_FLOAT_EQ(s.cameras[0].painted.intensity, 2.0f);
  EXPECT_EQ(s.cameras[0].painted.attribute, "paint");
  EXPECT_FALSE(s.cameras[1].painted.enabled);
  EXPECT_EQ(s.lighting, SinghLighting::Blended);
  EXPECT_TRUE(s.output.aov_weights && s.output.aov_dominant);
  EXPECT_FLOAT_EQ(s.meshes[0].adaptive_tolerance, 0.25f);
  EXPECT_EQ(s.meshes[0].adaptive_max_levels, 3);
}

TEST(SceneSingh, BadPaintedLightingAovsAreRejected) {
  expect_rejected(singh(R"([{"painted": {"intensity": -1, "attribute": "a"}}])"), "/cameras/0/painted/intensity",
                  ">= 0");
  expect_rejected(singh(R"([{"painted": {"intensity": 1}}])"), "/cameras/0/painted/file", "exactly one of");
  expect_rejected(singh(R"([{"painted": {"attribute": "a", "file": "w.txt"}}])"), "/cameras/0/painted/attribute",
                  "exactly one of");
  expect_rejected(singh(R"([{"painted": {"file": "no/such/weights.txt"}}])"), "/cameras/0/painted/file", "not found");
  expect_rejected(singh(kTwoCameras, R"(, "lighting": "headlight")"), "/lighting", "world | blended");
  expect_rejected(R"({"meshes": [{"procedural": "sphere"}], "lighting": "blended"})", "/lighting", "needs \"cameras\"");
  expect_rejected(R"({"meshes": [{"procedural": "sphere"}], "output": {"path": "o.exr", "aovs": ["weights"]}})",
                  "/output", "need \"cameras\"");
  expect_rejected(singh(kTwoCameras, R"(, "output": {"path": "o.png", "aovs": ["dominant"]})"), "/output/aovs", "EXR");
  expect_rejected(singh(kTwoCameras, R"(, "output": {"path": "o.exr", "aovs": ["normals"]})"), "/output/aovs/0",
                  "\"weights\" or \"dominant\"");
  expect_rejected(R"({"meshes": [{"procedural": "sphere", "subdivide_adaptive": {"tolerance": 0}}]})",
                  "/meshes/0/subdivide_adaptive/tolerance", "> 0");
  expect_rejected(R"({"meshes": [{"procedural": "sphere", "subdivide_adaptive": {"max_levels": 9}}]})",
                  "/meshes/0/subdivide_adaptive/max_levels", "[1, 8]");
}

// A scene with one mesh file (any file that exists: parsing does not read it) and `extra` in the mesh.
std::string mesh_file_scene(const std::string& extra) {
  return R"({"meshes": [{"file": "tests/bad_inputs/meshes/stl_ascii_broken.stl")" + extra + "}]}";
}

TEST(SceneMeshes, CreaseAngleLoadsWithItsDefault) {
  EXPECT_FLOAT_EQ(parse(mesh_file_scene("")).meshes[0].crease_angle, 60.0f);
  EXPECT_FLOAT_EQ(parse(mesh_file_scene(R"(, "crease_angle": 0)")).meshes[0].crease_angle, 0.0f);
  EXPECT_FLOAT_EQ(parse(mesh_file_scene(R"(, "crease_angle": 180)")).meshes[0].crease_angle, 180.0f);
  EXPECT_FLOAT_EQ(parse(mesh_file_scene(R"(, "crease_angle": 35.5)")).meshes[0].crease_angle, 35.5f);
}

TEST(SceneMeshes, BadCreaseAnglesAreRejected) {
  expect_rejected(mesh_file_scene(R"(, "crease_angle": -1)"), "/meshes/0/crease_angle", "from 0 to 180");
  expect_rejected(mesh_file_scene(R"(, "crease_angle": 180.5)"), "/meshes/0/crease_angle", "from 0 to 180");
  expect_rejected(mesh_file_scene(R"(, "crease_angle": "sharp")"), "/meshes/0/crease_angle", "expected a number");
  expect_rejected(mesh_file_scene(R"(, "crease_angle": [30])"), "/meshes/0/crease_angle", "expected a number");
  expect_rejected(R"({"meshes": [{"procedural": "box", "crease_angle": 30}]})", "/meshes/0/crease_angle",
                  "with \"file\" only");
}

// A widget scene with `widgets_text` as its "widgets" value.
std::string widgets(const std::string& widgets_text) {
  return R"({"meshes": [{"procedural": "helix"}], "widgets": )" + widgets_text + "}";
}

TEST(SceneWidgets, WidgetsLoadWithVolumesAndRelations) {
  const Scene s = parse(widgets(R"([
    {"type": "unwrap", "id": "a", "sphere": {"center": [0, 0, -0.5], "r_in": 0.3, "r_out": 0.5}, "normal": [0, 0, -2]},
    {"type": "fisheye", "id": "b", "parent": "a", "sphere": {"center": [0, 0, -0.5], "r_in": 0.05, "r_out": 0.1}, "magnification": 3},
    {"type": "clip", "id": "c", "box": {"center": [0, 1, 0], "size": [0.4, 0.2, 0.4], "rotate": {"axis": [0, 1, 0], "degrees": 90}}},
    {"type": "unwrap", "id": "d", "chain": "a", "box": {"center": [0.5, 0, -0.3], "size": [0.2, 0.2, 0.2], "falloff": 0.05},
     "destination": {"center": [0.5, -0.5], "scale": 1.5}}])"));
  ASSERT_EQ(s.widgets.size(), 4u);
  EXPECT_EQ(s.widgets[0].type, WidgetKind::Unwrap);
  EXPECT_TRUE(s.widgets[0].has_normal);
  EXPECT_FLOAT_EQ(s.widgets[0].normal.z, -1.0f);
  EXPECT_EQ(s.widgets[1].parent, 0);
  EXPECT_FLOAT_EQ(s.widgets[1].magnification, 3.0f);
  EXPECT_TRUE(s.widgets[2].volume.box);
  EXPECT_FLOAT_EQ(s.widgets[2].volume.half_size.y, 0.1f);
  EXPECT_NEAR(s.widgets[2].volume.axes[0].z, -1.0f, 1e-6f);  // x turned 90 degrees about y
  EXPECT_EQ(s.widgets[3].chain, 0);
  EXPECT_FALSE(s.widgets[3].auto_destination);
  EXPECT_FLOAT_EQ(s.widgets[3].destination_scale, 1.5f);
  EXPECT_TRUE(s.widgets[0].auto_destination);
}

TEST(SceneWidgets, BadWidgetsAreRejectedWithTheirPointer) {
  const std::string sphere = R"("sphere": {"center": [0, 0, 0], "r_in": 0.5, "r_out": 1})";
  expect_rejected(widgets(R"([{"type": "unwrap", "id": "a", "sphere": {"r_in": 1, "r_out": 1}}])"),
                  "/widgets/0/sphere/r_out", "more than r_in");
  expect_rejected(widgets(R"([{"type": "fisheye", "id": "a", )" + sphere + R"(, "magnification": 0}])"),
                  "/widgets/0/magnification", "m > 0");
  expect_rejected(widgets(R"([{"type": "fisheye", "id": "a", )" + sphere + R"(, "magnification": -2}])"),
                  "/widgets/0/magnification", "m > 0");
  expect_rejected(widgets(R"([{"type": "unwrap", "id": "a", )" + sphere + R"(, "parent": "zz"}])"), "/widgets/0/parent",
                  "does not exist");
  expect_rejected(widgets(R"([{"type": "unwrap", "id": "a", )" + sphere + R"(, "chain": "zz"}])"), "/widgets/0/chain",
                  "does not exist");
  expect_rejected(widgets(R"([{"type": "unwrap", "id": "a", )" + sphere +
                          R"(, "parent": "b"}, {"type": "unwrap", "id": "b", )" + sphere + R"(, "parent": "a"}])"),
                  "/widgets/0/parent", "cycle");
  // The layout's rule, checked at load since the loader and the layout share one check.
  expect_rejected(widgets(R"([{"type": "unwrap", "id": "a", )" + sphere + R"(},
                              {"type": "fisheye", "id": "b", "parent": "a",
                               "sphere": {"center": [0, 0, 0], "r_in": 0.1, "r_out": 0.2}},
                              {"type": "unwrap", "id": "c", "chain": "b", )" + sphere + "}]"),
                  "/widgets/2/chain", "\"b\" has another parent");
  expect_rejected(widgets(R"([{"type": "unwrap", "id": "a", )" + sphere + R"(, "chain": "a"}])"), "/widgets/0/chain",
                  "itself");
  expect_rejected(
      widgets(R"([{"type": "unwrap", "id": "a", )" + sphere + R"(}, {"type": "fisheye", "id": "b", "parent": "a",
                          "sphere": {"center": [0, 0, 0], "r_in": 0.2, "r_out": 0.6}}])"),
      "/widgets/1/parent", "inside");
  expect_rejected(widgets(R"([{"type": "clip", "id": "a", )" + sphere + "}]"), "/widgets/0/sphere", "box");
  expect_rejected(widgets(R"([{"type": "unwrap", "id": "a"}])"), "/widgets/0/box", "exactly one of");
  expect_rejected(
      widgets(R"([{"type": "unwrap", "id": "a", )" + sphere + R"(}, {"type": "unwrap", "id": "a", )" + sphere + "}]"),
      "/widgets/1/id", "already");
  expect_rejected(widgets(R"([{"type": "warp", "id": "a", )" + sphere + "}]"), "/widgets/0/type",
                  "unwrap | clip | fisheye");
  expect_rejected(widgets(R"([{"type": "clip", "id": "a", "normal": [0, 0, 1], "box": {}}])"), "/widgets/0/normal",
                  "only for unwrap");
  expect_rejected(widgets("[]"), "/widgets", "1 to 15");
  expect_rejected(R"({"meshes": [{"procedural": "sphere"}], "cameras": [{}], "widgets": [{}]})", "/widgets",
                  "cannot be combined");
}

TEST(SceneWidgets, DestinationFramesAreOffByDefaultAndLoad) {
  const std::string one = R"([{"type": "unwrap", "id": "a", "sphere": {"center": [0, 0, 0], "r_in": 0.2, "r_out": 0.4}}])";
  EXPECT_FALSE(parse(widgets(one)).destination_frames.enabled);
  const std::string text = widgets(one);
  const Scene d = parse(text.substr(0, text.size() - 1) + R"(, "destination_frames": {}})");
  EXPECT_TRUE(d.destination_frames.enabled);
  EXPECT_EQ(d.destination_frames.color, glm::vec3(1.0f, 0.0f, 0.0f));
  EXPECT_FLOAT_EQ(d.destination_frames.width, 2.0f);
  const Scene e = parse(text.substr(0, text.size() - 1) + R"(, "destination_frames": {"color": [0, 0.5, 1], "width": 3.5}})");
  EXPECT_EQ(e.destination_frames.color, glm::vec3(0.0f, 0.5f, 1.0f));
  EXPECT_FLOAT_EQ(e.destination_frames.width, 3.5f);
}

TEST(SceneWidgets, BadDestinationFramesAreRejected) {
  const std::string text =
      widgets(R"([{"type": "unwrap", "id": "a", "sphere": {"center": [0, 0, 0], "r_in": 0.2, "r_out": 0.4}}])");
  const auto with_frames = [&](const std::string& value) {
    return text.substr(0, text.size() - 1) + R"(, "destination_frames": )" + value + "}";
  };
  expect_rejected(with_frames(R"({"width": 0})"), "/destination_frames/width", "(0, 64]");
  expect_rejected(with_frames(R"({"width": 65})"), "/destination_frames/width", "(0, 64]");
  expect_rejected(with_frames(R"({"width": "thin"})"), "/destination_frames/width", "expected a number");
  expect_rejected(with_frames(R"({"color": [1, 0]})"), "/destination_frames/color", "3");
  expect_rejected(with_frames(R"({"color": [1, -1, 0]})"), "/destination_frames/color", ">= 0");
  expect_rejected(with_frames(R"({"colour": [1, 0, 0]})"), "/destination_frames/colour", "");
  expect_rejected(with_frames("true"), "/destination_frames", "expected an object");
  expect_rejected(R"({"meshes": [{"procedural": "sphere"}], "destination_frames": {}})", "/destination_frames",
                  "needs \"widgets\"");
}

// The loader chooses the projection mode once, from the section the scene has (the augmented
// one: test_scene_augmented.cpp).
TEST(SceneMode, EachSectionChoosesItsMode) {
  const std::string sphere = R"("meshes": [{"procedural": "sphere"}])";
  EXPECT_EQ(parse("{" + sphere + "}").mode, ProjectionMode::Linear);
  EXPECT_EQ(parse("{" + sphere + R"(, "camera": {"eye": [0, 0, 4]}})").mode, ProjectionMode::Linear);
  EXPECT_EQ(parse("{" + sphere + R"(, "cameras": [{}, {"eye": [1, 0, 5]}]})").mode, ProjectionMode::Singh);
  EXPECT_EQ(
      parse(
          "{" + sphere +
          R"(, "widgets": [{"type": "fisheye", "id": "f", "sphere": {"center": [0, 0, 0], "r_in": 0.2, "r_out": 0.4}}]})")
          .mode,
      ProjectionMode::Widgets);
  EXPECT_EQ(parse("{" + sphere + R"(, "panorama": {"keyframes": [{"eye": [0, 0, 5]}, {"eye": [5, 0, 0]}]}})").mode,
            ProjectionMode::Panorama);
  EXPECT_EQ(projection_mode_name(ProjectionMode::Linear), "linear");
  EXPECT_EQ(projection_mode_name(ProjectionMode::Augmented), "augmented");
}

TEST(ScenePanorama, KeyframesOrAPathLoad) {
  const Scene k = parse(
      R"({"meshes": [{"procedural": "sphere"}], "panorama": {"keyframes": [{"eye": [0, 0, 5]}, {"eye": [5, 0, 0]}],
    "occlusion": true, "blend": "paper", "r_out": 0.8, "r_in": 0.2, "destinations": [[-0.5, 0], [0.5, 0]]}})");
  ASSERT_EQ(k.mode, ProjectionMode::Panorama);
  EXPECT_EQ(k.panorama.keyframes.size(), 2u);
  EXPECT_TRUE(k.panorama.occlusion && k.panorama.paper_blend);
  EXPECT_FLOAT_EQ(k.panorama.destinations[1].x, 0.5f);
  const Scene p = parse(
      R"({"meshes": [{"procedural": "sphere"}], "panorama": {"path": {"cameras": [{"eye": [0, 0, 5]}, {"eye": [4, 0, 5]}], "samples": 5}}})");
  ASSERT_EQ(p.panorama.keyframes.size(), 5u);
  EXPECT_FLOAT_EQ(p.panorama.keyframes[1].eye.x, 1.0f);  // evenly along the path
  EXPECT_FALSE(p.panorama.paper_blend);
}

TEST(ScenePanorama, BadPanoramasAreRejected) {
  const std::string two = R"("keyframes": [{"eye": [0, 0, 5]}, {"eye": [5, 0, 0]}])";
  expect_rejected(R"({"meshes": [{"procedural": "sphere"}], "panorama": {"keyframes": [{"eye": [0, 0, 5]}]}})",
                  "/panorama/keyframes", "2 to 16");
  expect_rejected(R"({"meshes": [{"procedural": "sphere"}], "panorama": {}})", "/panorama/path", "exactly one of");
  expect_rejected(R"({"meshes": [{"procedural": "sphere"}], "camera": {}, "panorama": {)" + two + "}}", "/panorama",
                  "cannot be combined");
  expect_rejected(R"({"meshes": [{"procedural": "sphere"}], "panorama": {)" + two + R"(, "r_out": 0}})",
                  "/panorama/r_out", "> 0");
  expect_rejected(R"({"meshes": [{"procedural": "sphere"}], "panorama": {)" + two + R"(, "destinations": [[0, 0]]}})",
                  "/panorama/destinations", "one [x, y] per keyframe");
  expect_rejected(R"({"meshes": [{"procedural": "sphere"}], "panorama": {)" + two + R"(, "blend": "smooth"}})",
                  "/panorama/blend", "continuous | paper");
  expect_rejected(R"({"meshes": [{"procedural": "sphere"}], "panorama": {"keyframes": [{"eye": [0, 0, 0]}, {}]}})",
                  "/panorama/keyframes/0/center", "equals eye");
}

TEST(SceneFile, SyntaxErrorGivesLineAndColumn) {
  const auto path = std::filesystem::temp_directory_path() / "polyview_bad_syntax.json";
  std::ofstream(path) << "{\n  \"meshes\": [\n    {\"procedural\": \"sphere\",}\n  ]\n}\n";
  try {
    load_scene(path);
    ADD_FAILURE() << "accepted bad JSON";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_EQ(e.where(), "line 3, column 29") << e.what();
  }
  std::filesystem::remove(path);
}

TEST(SceneFile, MissingSceneFile) { EXPECT_THROW(load_scene("/no/such/scene.json"), InputError); }

TEST(SceneFile, RelativeMeshPathsResolveFromTheSceneFolder) {
  const auto dir = std::filesystem::temp_directory_path() / "polyview_rel_scene";
  std::filesystem::create_directories(dir / "meshes");
  std::ofstream(dir / "meshes" / "m.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::ofstream(dir / "scene.json") << R"({"meshes": [{"file": "meshes/m.obj"}]})";
  const Scene s = load_scene(dir / "scene.json");
  EXPECT_EQ(s.meshes[0].file, (dir / "meshes" / "m.obj").string());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pv
