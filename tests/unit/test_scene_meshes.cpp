// A scene's meshes as the renderer gets them: "subdivide_adaptive" splits a coarse mesh where
// Singh's projection bends its edges, until every edge's midpoint is within the tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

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

// A binary STL of the mesh's triangles (each facet its own corners, as STL stores them).
void write_stl(const std::filesystem::path& path, const Mesh& m) {
  std::string bytes(80, ' ');
  const auto put = [&](const void* p, size_t n) { bytes.append(static_cast<const char*>(p), n); };
  const auto count = static_cast<uint32_t>(m.indices.size() / 3);
  put(&count, 4);
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::vec3 n(0.0f);  // many writers leave the facet normal zero
    put(&n, 12);
    for (int k = 0; k < 3; ++k) put(&m.positions[m.indices[t + k]], 12);
    const uint16_t attribute = 0;
    put(&attribute, 2);
  }
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// A weights file and the crease angle reach the welded STL: the file holds one value per welded
// vertex (114 for this sphere, not the 1,344 facet corners), and subdivision interpolates them.
TEST(SceneMeshes, WeldedStlTakesAWeightsFileAndSubdivides) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("pv_weld_scene_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const Mesh sphere = make_sphere(16, 8);
  write_stl(dir / "sphere.stl", sphere);
  // In the order the mesh loads in (welded vertices in the order the facets first use them).
  std::ofstream weights(dir / "w.txt");
  for (const glm::vec3& p : load_mesh_file(dir / "sphere.stl").positions) weights << 0.5f * (p.y + 1.0f) << '\n';
  weights.close();
  const std::string text = R"({"output": {"width": 64, "height": 48},
    "cameras": [{"painted": {"file": "w.txt"}}, {"eye": [4, 0, 0]}],
    "meshes": [{"file": "sphere.stl", "subdivide": 1}]})";
  const Scene scene = parse_scene(nlohmann::json::parse(text), (dir / "s.json").string(), dir);
  const Mesh m = load_scene_meshes(scene)[0];
  ASSERT_EQ(m.scalars.size(), 1u);
  // 114 welded vertices + one per edge of the closed mesh (3F/2 = 336): a connected mesh.
  ASSERT_EQ(m.positions.size(), 114u + 336u);
  // Welded vertices carry the value written for them; midpoints the mean of their ends, which for
  // this function linear in the position is its value at the midpoint.
  for (size_t v = 0; v < m.positions.size(); ++v)
    EXPECT_NEAR(m.scalars[0].values[v], 0.5f * (m.positions[v].y + 1.0f), 1e-6f) << v;
  const std::string crease = R"({"meshes": [{"file": "sphere.stl", "crease_angle": 0}]})";
  EXPECT_GT(load_scene_meshes(parse_scene(nlohmann::json::parse(crease), "c.json", dir))[0].positions.size(), 114u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pv
