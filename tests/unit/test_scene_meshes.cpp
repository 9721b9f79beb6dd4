// A scene's meshes as the renderer gets them: "subdivide_adaptive" splits a coarse mesh where
// Singh's projection bends its edges, until every edge's midpoint is within the tolerance.
#include <gtest/gtest.h>

#include <cmath>

#include "render/scene_renderer.h"
#include "render/singh_setup.h"
#include "scene/scene.h"

namespace pv {
namespace {

// A coarse box seen by two cameras 90 degrees apart, blended by a positional influence around
// one corner (decay 2: smooth, so chord errors shrink 4x per halving): a strongly non-linear
// projection of its long straight edges.
Scene bent_box(const std::string& mesh_extra) {
  const std::string text = R"({
    "output": {"width": 320, "height": 240, "samples": 1},
    "cameras": [
      {"eye": [0, 0, 4], "center": [0, 0, 0], "fov_y": 50, "base": 1},
      {"eye": [4, 1, 1], "center": [1, 1, 1], "fov_y": 50, "positional": {"intensity": 4, "radius": 2.5, "decay": 2}}],
    "meshes": [{"procedural": "box")" +
                           mesh_extra + "}]}";
  return parse_scene(nlohmann::json::parse(text), "bent.json", ".");
}

// The largest distance in pixels between an edge's projected midpoint and the midpoint of its
// projected ends, over every edge of the mesh.
double worst_bend(const Scene& scene, const Mesh& mesh) {
  const PvSingh singh = singh_uniforms(scene);
  auto px = [&](glm::vec3 p) {
    const glm::vec3 s = glsl::pv_screen_from_clip(glsl::pv_singh_clip(singh, p, glsl::pv_zero_weights()));
    return glm::vec2(0.5f * (s.x + 1.0f) * 320.0f, 0.5f * (1.0f - s.y) * 240.0f);
  };
  double worst = 0.0;
  for (size_t t = 0; t < mesh.indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) {
      const glm::vec3 a = mesh.positions[mesh.indices[t + e]], b = mesh.positions[mesh.indices[t + (e + 1) % 3]];
      worst = std::max<double>(worst, glm::length(px(0.5f * (a + b)) - 0.5f * (px(a) + px(b))));
    }
  return worst;
}

TEST(SceneMeshes, AdaptiveSubdivisionStraightensBentEdges) {
  const Scene coarse = bent_box("");
  const Mesh before = load_scene_meshes(coarse)[0];
  EXPECT_GT(worst_bend(coarse, before), 3.0) << "the box's edges really bend";
  const Scene fine = bent_box(R"(, "subdivide_adaptive": {"tolerance": 0.5, "max_levels": 8})");
  const Mesh after = load_scene_meshes(fine)[0];
  EXPECT_GT(after.indices.size(), before.indices.size());
  EXPECT_LE(worst_bend(fine, after), 0.5) << after.indices.size() / 3 << " triangles";
  // Fewer triangles than uniform subdivision to the same depth would give.
  EXPECT_LT(after.indices.size(), before.indices.size() * 4096);
}

}  // namespace
}  // namespace pv
