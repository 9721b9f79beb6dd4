// Singh's painted weights, lighting and per-pixel outputs through the renderer: painted values
// from a vertex scalar or a weights file reach the vertex program (known answers and the CPU
// twin), bad painted input is rejected with its place, and EXR frames carry weights, the
// dominant camera and the depth along the master's axis.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "render/painted_weights.h"
#include "render/project_vertices.h"
#include "render/scene_renderer.h"
#include "render/singh_setup.h"
#include "scene/scene.h"

namespace pv {
namespace {

// Two cameras looking at a unit sphere from 60 degrees apart; `camera1` holds camera 1's extra
// keys (its influences), `root` extra root members.
Scene two_camera_scene(const std::string& camera1, const std::string& root = "", const std::string& base_dir = ".") {
  const std::string text = R"({
    "output": {"width": 96, "height": 64, "samples": 1, "path": "o.exr"},
    "cameras": [
      {"eye": [0, 0, 4], "center": [0, 0, 0], "fov_y": 40, "base": 1},
      {"eye": [3.46, 0, 2], "center": [0, 0, 0], "fov_y": 40)" +
                           camera1 + R"(}],
    "meshes": [{"procedural": "sphere"}])" +
                           root + "}";
  return parse_scene(nlohmann::json::parse(text), "painted.json", base_dir);
}

// The sphere with a scalar "paint" = f(position).
std::vector<Mesh> painted_sphere(float (*f)(glm::vec3)) {
  std::vector<Mesh> meshes{make_sphere(32, 16)};
  VertexScalar s{"paint", {}};
  for (const glm::vec3& p : meshes[0].positions) s.values.push_back(f(p));
  meshes[0].scalars.push_back(s);
  return meshes;
}

std::vector<glm::vec3> gpu_screen(const Scene& scene, const std::vector<Mesh>& meshes) {
  SceneRenderer renderer(scene, meshes, Backend::Auto);
  std::vector<glm::vec3> out;
  for (const glm::vec4& c : renderer.mesh_renderer().capture_clip_positions(renderer.mesh_ids()[0], glm::mat4(1.0f),
                                                                            scene_gpu_camera(scene)))
    out.push_back(glsl::pv_screen_from_clip(c));
  return out;
}

TEST(SinghPainted, OverwhelmingPaintReproducesThePaintedCamera) {
  // Camera 0 has base 1; camera 1 paints 1000 on every vertex: weight ~0.999 on camera 1.
  const Scene scene = two_camera_scene(R"(, "painted": {"intensity": 1000, "attribute": "paint"})");
  const std::vector<Mesh> meshes = painted_sphere([](glm::vec3) { return 1.0f; });
  const std::vector<glm::vec3> gpu = gpu_screen(scene, meshes);
  const PvSingh singh = singh_uniforms(scene);
  double worst = 0.0;
  for (size_t v = 0; v < gpu.size(); ++v)
    worst = std::max<double>(worst, glm::length(gpu[v] - project_point(singh.cameras[1], meshes[0].positions[v])));
  EXPECT_LT(worst, 5e-3) << "1/1001 of the weight stays on camera 0";
  // Without the paint the image would be camera 0's, far from camera 1's.
  double apart = 0.0;
  for (const glm::vec3& p : meshes[0].positions)
    apart =
        std::max<double>(apart, glm::length(project_point(singh.cameras[0], p) - project_point(singh.cameras[1], p)));
  EXPECT_GT(apart, 0.3);
}

TEST(SinghPainted, VaryingPaintMatchesTheCpuTwin) {
  const Scene scene = two_camera_scene(R"(, "painted": {"intensity": 3, "attribute": "paint"})");
  const std::vector<Mesh> meshes = painted_sphere([](glm::vec3 p) { return 0.5f + 0.5f * std::sin(3.0f * p.x + p.y); });
  const std::vector<glm::vec3> gpu = gpu_screen(scene, meshes);
  const PvSingh singh = singh_uniforms(scene);
  const std::vector<PvWeights> painted = painted_values(scene, meshes[0]);
  double worst = 0.0, w1_min = 1.0, w1_max = 0.0;
  for (size_t v = 0; v < gpu.size(); ++v) {
    const glm::vec3 p = meshes[0].positions[v];
    worst = std::max<double>(
        worst, glm::length(gpu[v] - glsl::pv_screen_from_clip(glsl::pv_singh_clip(singh, p, painted[v]))));
    const float w1 = glsl::pv_weight_at(glsl::pv_singh_weights(singh, p, painted[v]), 1);
    w1_min = std::min<double>(w1_min, w1);
    w1_max = std::max<double>(w1_max, w1);
  }
  EXPECT_LT(worst, 1e-4);
  // `polyview project`'s batched twin sees the same paint.
  const std::vector<ProjectedMesh> projected = project_scene(scene, meshes);
  double worst_project = 0.0;
  for (size_t v = 0; v < gpu.size(); ++v)
    worst_project = std::max<double>(worst_project, glm::length(gpu[v] - projected[0].screen[v]));
  EXPECT_LT(worst_project, 1e-4);
  EXPECT_LT(w1_min, 0.1);  // the paint really varies the weights
  EXPECT_GT(w1_max, 0.7);
}

// A real file's vertex property as the paint: the scanned bunny's per-vertex "confidence" (PLY),
// through the scene, subdivided once (the paint interpolated), on the GPU and in the CPU twin.
TEST(SinghPainted, PlyVertexPropertyPaintsThroughTheScene) {
  const char* data = std::getenv("POLYVIEW_DATA");
  ASSERT_NE(data, nullptr) << "run through ctest (the test_data fixture sets POLYVIEW_DATA)";
  const std::string text = R"({
    "output": {"width": 96, "height": 64},
    "cameras": [
      {"eye": [0, 0.1, 0.4], "center": [-0.02, 0.1, 0], "fov_y": 40, "base": 0.2},
      {"eye": [0.35, 0.1, 0.2], "center": [-0.02, 0.1, 0], "fov_y": 40, "painted": {"intensity": 2, "attribute": "confidence"}}],
    "meshes": [{"file": "${POLYVIEW_DATA}/bunny.ply", "subdivide": 1}]})";
  const Scene scene = parse_scene(nlohmann::json::parse(text), "bunny_painted.json", ".");
  const std::vector<Mesh> meshes = load_scene_meshes(scene);
  const std::vector<PvWeights> painted = painted_values(scene, meshes[0]);
  ASSERT_EQ(painted.size(), meshes[0].positions.size());
  float lo = 1.0f, hi = 0.0f;
  for (const PvWeights& p : painted)
    lo = std::min(lo, glsl::pv_weight_at(p, 1)), hi = std::max(hi, glsl::pv_weight_at(p, 1));
  EXPECT_LT(lo, 0.3f);  // the scan's confidence varies over the surface
  EXPECT_GT(hi, 0.8f);
  const std::vector<glm::vec3> gpu = gpu_screen(scene, meshes);
  const PvSingh singh = singh_uniforms(scene);
  double worst = 0.0;
  for (size_t v = 0; v < gpu.size(); ++v)
    worst = std::max<double>(worst, glm::length(gpu[v] - glsl::pv_screen_from_clip(glsl::pv_singh_clip(
                                                             singh, meshes[0].positions[v], painted[v]))));
  EXPECT_LT(worst, 1e-4);
}

TEST(SinghPainted, WeightsFileAttachesBeforeSubdivision) {
  const auto dir = std::filesystem::temp_directory_path() / "polyview_painted_file";
  std::filesystem::create_directories(dir);
  const size_t n = make_sphere().positions.size();
  {
    std::ofstream out(dir / "w.txt");
    out << "# one value per vertex\n";
    for (size_t v = 0; v < n; ++v) out << (v % 2 ? "1\n" : "0\n");
  }
  const Scene scene = two_camera_scene(R"(, "painted": {"file": "w.txt"})", "", dir.string());
  std::vector<Mesh> meshes = load_scene_meshes(scene);
  const std::vector<PvWeights> painted = painted_values(scene, meshes[0]);
  ASSERT_EQ(painted.size(), n);
  EXPECT_EQ(glsl::pv_weight_at(painted[1], 1), 1.0f);
  EXPECT_EQ(glsl::pv_weight_at(painted[2], 1), 0.0f);
  EXPECT_EQ(glsl::pv_weight_at(painted[1], 0), 0.0f);  // camera 0 paints nothing
  // One value short: the file is named, with the counts.
  std::ofstream(dir / "w.txt", std::ios::trunc) << "1 0 1\n";
  try {
    load_scene_meshes(scene);
    ADD_FAILURE() << "a short weights file was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("w.txt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(std::to_string(n)), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/cameras/1/painted/file"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "w.txt", std::ios::trunc) << "nan\n";
  EXPECT_THROW(load_scene_meshes(scene), InputError);
  std::filesystem::remove_all(dir);
}

TEST(SinghPainted, MissingAttributeAndNaNAreRejected) {
  const Scene scene = two_camera_scene(R"(, "painted": {"attribute": "nope"})");
  try {
    check_painted_values(scene, painted_sphere([](glm::vec3) { return 1.0f; }));
    ADD_FAILURE() << "an absent attribute was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "/cameras/1/painted/attribute");
    EXPECT_NE(std::string(e.what()).find("paint"), std::string::npos) << "lists what there is: " << e.what();
  }
  const Scene named = two_camera_scene(R"(, "painted": {"attribute": "paint"})");
  EXPECT_THROW(
      check_painted_values(named, painted_sphere([](glm::vec3 p) { return p.x > 0.5f ? std::nanf("") : 0.0f; })),
      InputError);
}

// EXR outputs (one sample per pixel): weights sum to the coverage, the dominant channel is their argmax (-1 on the
// background), and Z is the depth along the master's axis (a sphere of radius 1 at distance 4:
// 3 at the image center).
TEST(SinghOutputs, WeightsDominantAndDepthChannels) {
  const Scene scene = two_camera_scene(
      R"(, "directional": {"intensity": 4, "radius": 0.3, "decay": 1})",
      R"(, "output": {"width": 96, "height": 64, "samples": 1, "path": "o.exr", "aovs": ["weights", "dominant"]})");
  SceneRenderer renderer(scene, load_scene_meshes(scene), Backend::Auto);
  const Image image = renderer.render(0);
  ASSERT_EQ(image.channels.size(), 3u);
  EXPECT_EQ(image.channels[0].name, "singh.w0");
  EXPECT_EQ(image.channels[1].name, "singh.w1");
  EXPECT_EQ(image.channels[2].name, "singh.dominant");
  const size_t pixels = static_cast<size_t>(image.width) * image.height;
  int covered = 0, both = 0;
  bool saw_0 = false, saw_1 = false;
  for (size_t p = 0; p < pixels; ++p) {
    const float a = image.rgba[p * 4 + 3], w0 = image.channels[0].values[p], w1 = image.channels[1].values[p];
    const float dominant = image.channels[2].values[p];
    EXPECT_NEAR(w0 + w1, a, 1e-3) << "pixel " << p;
    if (a == 0.0f) {
      EXPECT_EQ(dominant, -1.0f) << "pixel " << p;
    }
    if (a == 1.0f) {
      ++covered;
      // One fragment per pixel writes both (with multisampling, one sample gives the index and
      // all average the weights, so near a fold of the surface they may disagree).
      EXPECT_EQ(dominant, w1 > w0 ? 1.0f : 0.0f) << "pixel " << p << " w " << w0 << " " << w1;
      saw_0 |= dominant == 0.0f;
      saw_1 |= dominant == 1.0f;
      both += w0 > 0.05f && w1 > 0.05f;
    }
  }
  EXPECT_GT(covered, 500);
  EXPECT_TRUE(saw_0 && saw_1) << "both cameras draw part of the sphere";
  EXPECT_GT(both, 50) << "and blend between";
  ASSERT_EQ(image.depth.size(), pixels);
  const float far = scene.cameras[0].camera.far;
  EXPECT_EQ(image.depth[0], far) << "background reports the far distance";
}

TEST(SinghOutputs, DepthOfIdenticalCamerasEqualsTheLinearDepth) {
  const char* camera = R"("eye": [0.3, 0.2, 4], "center": [0, 0, 0], "fov_y": 40, "near": 0.5, "far": 10)";
  const std::string singh_text = std::string(R"({"output": {"width": 64, "height": 48, "samples": 1, "path": "o.exr"},
    "cameras": [{)") + camera + R"(, "base": 1}, {)" +
                                 camera + R"(, "base": 1}], "meshes": [{"procedural": "sphere"}]})";
  const std::string linear_text = std::string(R"({"output": {"width": 64, "height": 48, "samples": 1, "path": "o.exr"},
    "camera": {)") + camera + R"(}, "meshes": [{"procedural": "sphere"}]})";
  const Scene singh = parse_scene(nlohmann::json::parse(singh_text), "singh.json", ".");
  const Scene linear = parse_scene(nlohmann::json::parse(linear_text), "linear.json", ".");
  const Image a = SceneRenderer(singh, load_scene_meshes(singh), Backend::Auto).render(0);
  const Image b = SceneRenderer(linear, load_scene_meshes(linear), Backend::Auto).render(0);
  ASSERT_EQ(a.depth.size(), b.depth.size());
  double worst = 0.0;
  for (size_t p = 0; p < a.depth.size(); ++p) worst = std::max<double>(worst, std::abs(a.depth[p] - b.depth[p]));
  EXPECT_LT(worst, 2e-3);
  EXPECT_NEAR(a.depth[(24 * 64 + 32)], 3.0f, 0.05f);
}

// Blended lighting: with the cameras' rotations equal it changes nothing; with all weight on a
// turned camera, the sphere is lit as that camera sees it, so the image changes.
TEST(SinghLighting, BlendedLightingFollowsTheBlendedCamera) {
  auto render = [](const std::string& root) {
    const Scene s = two_camera_scene(R"(, "base": 1000)", R"(, "lights": [{"direction": [1, 0, 0.3]}])" + root);
    return SceneRenderer(s, load_scene_meshes(s), Backend::Auto).render(0).rgba;
  };
  const std::vector<float> world = render("");
  const std::vector<float> blended = render(R"(, "lighting": "blended")");
  double diff = 0.0;
  for (size_t i = 0; i < world.size(); ++i) diff = std::max<double>(diff, std::abs(world[i] - blended[i]));
  EXPECT_GT(diff, 0.2);
  // The CPU twin: a blended rotation equal to the master's leaves vectors alone.
  const Scene s = two_camera_scene("");
  const PvSingh singh = singh_uniforms(s);
  const glm::vec3 v(0.3f, -0.5f, 0.8f);
  EXPECT_LT(glm::length(glsl::pv_blended_lighting_vector(singh, singh.rotations[0], v) - v), 1e-5f);
}

}  // namespace
}  // namespace pv
