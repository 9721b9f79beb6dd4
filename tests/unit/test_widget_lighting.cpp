// Widgets and keyframe panoramas are lit as the camera that draws each vertex sees it (lighting
// `blended` by default): an unwrapped piece shows its front faces shaded like the rest of the model,
// as the widgets paper draws them (Figs. 3, 6, 20), instead of facing away from every light.
#include <gtest/gtest.h>

#include <string>

#include "render/scene_renderer.h"
#include "scene/scene.h"

namespace pv {
namespace {

struct Brightness {
  double piece = 0.0, model = 0.0;  // mean luminance of the model's pixels inside / outside the destination box
};

// The Fig. 3 helix (scenes/widgets_fig3_unwrap_helix.json) rendered with `lighting` ("" = the default).
Brightness fig3_brightness(const std::string& lighting) {
  nlohmann::json doc = nlohmann::json::parse(R"({
    "output": {"width": 240, "height": 160, "samples": 1, "background": [0, 0, 0, 0], "path": "o.png"},
    "camera": {"eye": [0, 1.1, 3.8], "center": [0, 0, 0], "fov_y": 40, "near": 0.1, "far": 20},
    "widgets": [{"type": "unwrap", "id": "back_coil", "normal": [0.48, 0.28, -0.83],
      "box": {"center": [0.375, 0.0267, -0.6495], "size": [1.2, 0.27, 0.3],
              "rotate": {"axis": [-0.0339, 0.9994, -0.0091], "degrees": 150.018}, "falloff": 0.12}}],
    "meshes": [{"procedural": "helix", "color": [0.3, 0.55, 0.85]}],
    "lights": [{"type": "directional", "direction": [0.5, 1, 0.8]}, {"type": "headlight", "intensity": 0.3}]})");
  if (!lighting.empty()) doc["lighting"] = lighting;
  const Scene scene = parse_scene(doc, "fig3.json", ".");
  const std::vector<Mesh> meshes = load_scene_meshes(scene);
  SceneRenderer renderer(scene, meshes, Backend::Auto);
  const Image image = renderer.render(0);
  const nlohmann::json report = nlohmann::json::parse(renderer.widget_setup().report);
  const nlohmann::json& box = report["widgets"][0]["box"];
  const int w = image.width, h = image.height;
  const double x0 = (box["min"][0].get<double>() + 1) * 0.5 * w, x1 = (box["max"][0].get<double>() + 1) * 0.5 * w;
  const double y0 = (1 - box["max"][1].get<double>()) * 0.5 * h, y1 = (1 - box["min"][1].get<double>()) * 0.5 * h;
  double sum[2] = {0, 0};
  int count[2] = {0, 0};
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const float* p = &image.rgba[(static_cast<size_t>(j) * w + i) * 4];
      if (p[3] < 0.99f) continue;  // the model's pixels only
      const bool inside = i + 0.5 > x0 && i + 0.5 < x1 && j + 0.5 > y0 && j + 0.5 < y1;
      sum[inside] += 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      ++count[inside];
    }
  EXPECT_GT(count[1], 200) << "the piece covers too few pixels to measure";
  EXPECT_GT(count[0], 2000);
  return {sum[1] / std::max(count[1], 1), sum[0] / std::max(count[0], 1)};
}

TEST(WidgetLighting, AnUnwrappedPieceIsLitLikeTheModelByDefault) {
  const Brightness by_default = fig3_brightness(""), blended = fig3_brightness("blended"),
                   world = fig3_brightness("world");
  std::printf("piece / model mean luminance: default %.3f / %.3f, blended %.3f / %.3f, world %.3f / %.3f\n",
              by_default.piece, by_default.model, blended.piece, blended.model, world.piece, world.model);
  EXPECT_EQ(by_default.piece, blended.piece);
  EXPECT_EQ(by_default.model, blended.model);
  EXPECT_GT(by_default.piece, 0.7 * by_default.model);  // comparable: seen, and shaded, as the model
  EXPECT_LT(world.piece, 0.5 * world.model);            // world lighting: the piece faces away from the lights
}

TEST(WidgetLighting, KeyframePanoramasDefaultToBlendedAndSinghScenesToWorld) {
  const auto lighting_of = [](const std::string& text) {
    return parse_scene(nlohmann::json::parse(text), "s.json", ".").lighting;
  };
  const std::string mesh = R"("meshes": [{"procedural": "sphere"}])";
  EXPECT_EQ(lighting_of(R"({"panorama": {"keyframes": [{"eye": [0, 0, 5]}, {"eye": [5, 0, 0]}]}, )" + mesh + "}"),
            SinghLighting::Blended);
  EXPECT_EQ(lighting_of(R"({"cameras": [{"eye": [0, 0, 5]}], )" + mesh + "}"), SinghLighting::World);
  EXPECT_EQ(lighting_of(R"({)" + mesh + "}"), SinghLighting::World);
}

}  // namespace
}  // namespace pv
