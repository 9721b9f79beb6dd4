// Keyframe panorama scenes through the renderer: the GPU's projection (the keyframes' weights as
// painted values, a points blend in the compute pass) equals the CPU twin `polyview project`
// uses; a keyframe whose view ray misses the model is bad input naming it.
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/error.h"
#include "render/project_vertices.h"
#include "render/scene_renderer.h"
#include "scene/scene.h"

namespace pv {
namespace {

// The knotted mug seen from its left, front and right.
Scene mug_panorama(const std::string& extra) {
  const std::string text = R"({"output": {"width": 480, "height": 200, "samples": 1},
    "meshes": [{"procedural": "knotted_mug"}],
    "panorama": {"keyframes": [
      {"eye": [-3, 0.3, 1.5], "center": [0, 0, 0], "fov_y": 40},
      {"eye": [0, 0.3, 3.2], "center": [0, 0, 0], "fov_y": 40},
      {"eye": [3, 0.3, 1.5], "center": [0, 0, 0], "fov_y": 40}])" +
                           extra + "}}";
  return parse_scene(nlohmann::json::parse(text), "panorama.json", ".");
}

TEST(PanoramaScenes, GpuEqualsCpuTwin) {
  const Scene scene = mug_panorama("");
  const std::vector<Mesh> meshes = load_scene_meshes(scene);
  SceneRenderer renderer(scene, meshes, Backend::Auto);
  const std::vector<glm::vec4> clip =
      renderer.mesh_renderer().capture_clip_positions(renderer.mesh_ids()[0], glm::mat4(1.0f), renderer.frame_camera());
  const std::vector<ProjectedMesh> cpu = project_scene(scene, meshes);
  double worst = 0.0;
  for (size_t v = 0; v < clip.size(); ++v)
    worst = std::max<double>(worst, glm::length(glsl::pv_screen_from_clip(clip[v]) - cpu[0].screen[v]));
  EXPECT_LT(worst, 1e-4);
  // Every keyframe draws part of the mug.
  std::vector<int> drawn(3, 0);
  for (const PvWeights& w : renderer.panorama_setup().weights[0])
    for (int k = 0; k < 3; ++k) drawn[static_cast<size_t>(k)] += glsl::pv_weight_at(w, k) > 0.5f;
  for (int k = 0; k < 3; ++k) EXPECT_GT(drawn[static_cast<size_t>(k)], 500) << "keyframe " << k;
}

TEST(PanoramaScenes, AKeyframeThatMissesTheModelIsNamed) {
  const Scene scene = parse_scene(nlohmann::json::parse(R"({"meshes": [{"procedural": "sphere"}],
    "panorama": {"keyframes": [{"eye": [0, 0, 5], "center": [0, 0, 0]}, {"eye": [0, 0, 5], "center": [0, 5, 0]}]}})"),
                                  "miss.json", ".");
  try {
    SceneRenderer renderer(scene, load_scene_meshes(scene), Backend::Auto);
    ADD_FAILURE() << "a keyframe looking past the model was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "/panorama/keyframes/1") << e.what();
  }
}

}  // namespace
}  // namespace pv
