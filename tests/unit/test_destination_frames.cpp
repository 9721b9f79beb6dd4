// "destination_frames": each widget's destination area outlined where the layout report puts it,
// in the colour image only (depth and AOVs untouched), and as <rect>s in the `project` SVG.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "render/destination_frames.h"
#include "render/project_vertices.h"
#include "render/scene_renderer.h"
#include "scene/scene.h"

namespace pv {
namespace {

// The Fig. 3 helix with its unwrap widget, at a small size; `extra` adds top-level keys.
Scene helix_unwrap(const std::string& extra, const std::string& path = "o.png") {
  const std::string text = R"({
    "output": {"width": 240, "height": 160, "samples": 1, "path": ")" + path + R"("},
    "camera": {"eye": [0, 1.1, 3.8], "center": [0, 0, 0], "fov_y": 40, "near": 0.1, "far": 20},
    "widgets": [{"type": "unwrap", "id": "back_coil", "normal": [0.48, 0.28, -0.83],
      "box": {"center": [0.375, 0.0267, -0.6495], "size": [1.2, 0.27, 0.3],
              "rotate": {"axis": [-0.0339, 0.9994, -0.0091], "degrees": 150.018}, "falloff": 0.12}}],
    "meshes": [{"procedural": "helix"}])" + extra + "}";
  return parse_scene(nlohmann::json::parse(text), "frames.json", ".");
}

// The destination box in pixels (x right, y down), as the layout reports it.
struct PixelBox {
  float x0, y0, x1, y1;
};
PixelBox pixel_box(const ScreenBox& b, int w, int h) {
  return {(b.min.x + 1) * 0.5f * w, (1 - b.max.y) * 0.5f * h, (b.max.x + 1) * 0.5f * w, (1 - b.min.y) * 0.5f * h};
}

// Distance from the pixel's center to the box's outline, in pixels: the largest axis distance
// outside (the frame has square corners), the nearest side's inside.
float distance_to_outline(const PixelBox& b, int i, int j) {
  const float x = i + 0.5f, y = j + 0.5f;
  const float dx = std::max({b.x0 - x, 0.0f, x - b.x1}), dy = std::max({b.y0 - y, 0.0f, y - b.y1});
  if (dx > 0 || dy > 0) return std::max(dx, dy);
  return std::min({x - b.x0, b.x1 - x, y - b.y0, b.y1 - y});
}

TEST(DestinationFrames, DrawnWhereTheLayoutPutsTheDestinationAndNowhereElse) {
  const Scene plain = helix_unwrap("");
  const Scene framed = helix_unwrap(R"(, "destination_frames": {"color": [0, 1, 0], "width": 3})");
  const std::vector<Mesh> meshes = load_scene_meshes(plain);
  SceneRenderer a(plain, meshes, Backend::Auto), b(framed, meshes, Backend::Auto);
  const Image before = a.render(0), after = b.render(0);
  // The box as the layout report (log and image metadata) states it.
  const nlohmann::json report = nlohmann::json::parse(b.widget_setup().report);
  ASSERT_EQ(report["widgets"].size(), 1u);
  ASSERT_EQ(report["widgets"][0]["placement"], "left") << report;
  const nlohmann::json& reported = report["widgets"][0]["box"];
  const ScreenBox stated{{reported["min"][0], reported["min"][1]}, {reported["max"][0], reported["max"][1]}};
  const PixelBox box = pixel_box(stated, 240, 160);
  ASSERT_GT(box.x1 - box.x0, 10.0f);
  ASSERT_GT(box.y1 - box.y0, 10.0f);
  size_t changed = 0, pure = 0;
  for (int j = 0; j < 160; ++j)
    for (int i = 0; i < 240; ++i) {
      const float* p = &after.rgba[(static_cast<size_t>(j) * 240 + i) * 4];
      const float* q = &before.rgba[(static_cast<size_t>(j) * 240 + i) * 4];
      const bool differs = p[0] != q[0] || p[1] != q[1] || p[2] != q[2] || p[3] != q[3];
      const float d = distance_to_outline(box, i, j);
      if (differs) {
        ++changed;
        EXPECT_LE(d, 1.5f + 0.5f) << "pixel " << i << "," << j << " is off the frame";
      }
      if (d <= 1.5f - 0.5f) {  // well inside the 3-pixel line: fully covered, exactly its colour
        EXPECT_EQ(glm::vec4(p[0], p[1], p[2], p[3]), glm::vec4(0, 1, 0, 1)) << i << "," << j;
        ++pure;
      }
    }
  const float perimeter = 2 * (box.x1 - box.x0 + box.y1 - box.y0);
  EXPECT_GT(static_cast<float>(pure), perimeter);          // at least one full pixel ring
  EXPECT_LT(static_cast<float>(changed), perimeter * 5);  // a line about 3 pixels wide
}

TEST(DestinationFrames, DepthAndAovsKeepTheModels) {
  Scene plain = helix_unwrap("", "o.exr"), framed = helix_unwrap(R"(, "destination_frames": {})", "o.exr");
  for (Scene* s : {&plain, &framed}) s->output.aov_weights = true;
  const std::vector<Mesh> meshes = load_scene_meshes(plain);
  SceneRenderer a(plain, meshes, Backend::Auto), b(framed, meshes, Backend::Auto);
  const Image before = a.render(0), after = b.render(0);
  ASSERT_FALSE(before.depth.empty());
  EXPECT_EQ(after.depth, before.depth);
  ASSERT_EQ(after.channels.size(), before.channels.size());
  ASSERT_FALSE(after.channels.empty());
  for (size_t c = 0; c < after.channels.size(); ++c) EXPECT_EQ(after.channels[c].values, before.channels[c].values);
  EXPECT_NE(after.rgba, before.rgba) << "the frame is in the colour";
}

TEST(DestinationFrames, ProjectSvgHasTheFrames) {
  const Scene framed = helix_unwrap(R"(, "destination_frames": {"color": [1, 0, 0], "width": 2})");
  const std::vector<Mesh> meshes = load_scene_meshes(framed);
  std::ostringstream with, without;
  write_projected_svg(framed, meshes, with);
  write_projected_svg(helix_unwrap(""), meshes, without);
  EXPECT_EQ(without.str().find("<rect x="), std::string::npos);
  const PixelBox box = pixel_box(widget_setup(framed, meshes).layout.widgets[0].box, 240, 160);
  char rect[160];
  std::snprintf(rect, sizeof rect, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"none\" stroke=\"#ff0000\"",
                box.x0, box.y0, box.x1 - box.x0, box.y1 - box.y0);
  const std::string svg = with.str();
  EXPECT_NE(svg.find(rect), std::string::npos) << svg.substr(svg.size() - 300);
  EXPECT_LT(svg.find(rect), svg.find("</svg>"));
  EXPECT_GT(svg.find(rect), svg.rfind("<polygon")) << "drawn after the model";
}

TEST(DestinationFrames, CoverageIsExactOnASyntheticImage) {
  Image image;
  image.width = 10;
  image.height = 10;
  image.rgba.assign(400, 0.0f);
  // Canonical [-0.6, 0.6] = pixels [2, 8] on both axes; a 1-pixel line covers [1.5, 2.5] etc.
  draw_destination_frames(image, {{{-0.6f, -0.6f}, {0.6f, 0.6f}}}, {true, {1, 1, 1}, 1.0f});
  const auto alpha = [&](int i, int j) { return image.rgba[(static_cast<size_t>(j) * 10 + i) * 4 + 3]; };
  EXPECT_FLOAT_EQ(alpha(1, 5), 0.5f);  // [1, 2] half inside [1.5, 2.5]
  EXPECT_FLOAT_EQ(alpha(2, 5), 0.5f);
  EXPECT_FLOAT_EQ(alpha(1, 1), 0.25f);  // the corner: a quarter
  EXPECT_FLOAT_EQ(alpha(5, 5), 0.0f);   // inside the box
  EXPECT_FLOAT_EQ(alpha(0, 5), 0.0f);   // outside the line
  EXPECT_FLOAT_EQ(alpha(5, 7), 0.5f);
}

}  // namespace
}  // namespace pv
