// Singh's depth remapping decides what occludes what (the paper's Fig. 9d-e): the same two
// meshes, the same cameras; only the depth range (z0, z1) of the camera that draws the far
// mesh changes, and the surface visible at the image's center flips.
#include <gtest/gtest.h>

#include "render/scene_renderer.h"
#include "scene/scene.h"

namespace pv {
namespace {

// A red box in front of a blue sphere on the view axis. Camera 0 (base weight) draws the box;
// camera 1, at the same place, draws the sphere through a strong positional influence that
// does not reach the box. Flat colors: ambient light only.
Scene occlusion_scene(float z0, float z1) {
  const std::string text = R"({
    "output": {"width": 64, "height": 64, "samples": 1, "background": [0, 0, 0, 1]},
    "cameras": [
      {"eye": [0, 0, 5], "center": [0, 0, 0], "fov_y": 30, "near": 0.1, "far": 20, "base": 1},
      {"eye": [0, 0, 5], "center": [0, 0, -1], "fov_y": 30, "near": 0.1, "far": 20,
       "positional": {"intensity": 1000, "radius": 0.9, "decay": 1},
       "viewport": {"z0": )" +
                           std::to_string(z0) + R"(, "z1": )" + std::to_string(z1) + R"(}}],
    "meshes": [
      {"procedural": "box", "color": [1, 0, 0], "transform": {"translate": [0, 0, 1], "scale": 0.3}},
      {"procedural": "sphere", "color": [0, 0, 1], "transform": {"translate": [0, 0, -1], "scale": 0.5}}],
    "lights": [], "ambient": [1, 1, 1]})";
  return parse_scene(nlohmann::json::parse(text), "occlusion.json", ".");
}

glm::vec3 center_pixel(const Scene& scene) {
  SceneRenderer renderer(scene, load_scene_meshes(scene), Backend::Auto);
  const Image image = renderer.render(0);
  const size_t i = (static_cast<size_t>(image.height / 2) * image.width + image.width / 2) * 4;
  return {image.rgba[i], image.rgba[i + 1], image.rgba[i + 2]};
}

TEST(SinghDepth, DepthRangeOfOneCameraFlipsTheVisibleSurface) {
  // Same depth mapping for both cameras: the box, nearer in 3D, is in front.
  const glm::vec3 plain = center_pixel(occlusion_scene(0.0f, 1.0f));
  EXPECT_GT(plain.r, 0.9f);
  EXPECT_LT(plain.b, 0.1f);
  // The sphere's camera maps its depths into [0, 0.05]: the sphere now wins the depth test.
  const glm::vec3 remapped = center_pixel(occlusion_scene(0.0f, 0.05f));
  EXPECT_LT(remapped.r, 0.1f);
  EXPECT_GT(remapped.b, 0.9f);
}

}  // namespace
}  // namespace pv
