// Widget scenes through the renderer: the GPU's projection (compute pass, captured through the
// vertex program) equals the CPU twin `polyview project` uses, vertices outside every volume
// land exactly where the default camera puts them, and the layout's boxes are on screen and
// clear of the model (checked on the CPU projection).
#include <gtest/gtest.h>

#include "render/project_vertices.h"
#include "render/scene_renderer.h"
#include "scene/scene.h"

namespace pv {
namespace {

// The knotted mug with an unwrap, a clipping box round its inner knot and a fish-eye child of
// the unwrap: every widget type and a parent-child pair.
Scene mug_widgets() {
  const char* text = R"({
    "output": {"width": 320, "height": 200, "samples": 1},
    "camera": {"eye": [0.3, 0.6, 3.4], "center": [0, 0, 0], "fov_y": 40},
    "meshes": [{"procedural": "knotted_mug", "subdivide": 1}],
    "widgets": [
      {"type": "unwrap", "id": "back", "sphere": {"center": [0, 0.1, -0.72], "r_in": 0.35, "r_out": 0.6}},
      {"type": "fisheye", "id": "lens", "parent": "back", "sphere": {"center": [0, 0.1, -0.72], "r_in": 0.1, "r_out": 0.2}, "magnification": 2},
      {"type": "clip", "id": "knot", "box": {"center": [0, 0, 0], "size": [1.0, 1.0, 1.0]}}]})";
  return parse_scene(nlohmann::json::parse(text), "mug_widgets.json", ".");
}

TEST(WidgetScenes, GpuEqualsCpuTwinAndOutsideIsTheDefaultCamera) {
  const Scene scene = mug_widgets();
  const std::vector<Mesh> meshes = load_scene_meshes(scene);
  SceneRenderer renderer(scene, meshes, Backend::Auto);
  const std::vector<glm::vec4> clip =
      renderer.mesh_renderer().capture_clip_positions(renderer.mesh_ids()[0], glm::mat4(1.0f), renderer.frame_camera());
  const std::vector<ProjectedMesh> cpu = project_scene(scene, meshes);
  const WidgetSetup& setup = renderer.widget_setup();
  double worst = 0.0;
  size_t outside = 0, moved = 0;
  for (size_t v = 0; v < clip.size(); ++v) {
    worst = std::max<double>(worst, glm::length(glsl::pv_screen_from_clip(clip[v]) - cpu[0].screen[v]));
    const PvWeights w = glsl::pv_widget_weights(setup.singh, setup.widgets, cpu[0].world[v]);
    if (glsl::pv_weight_at(w, 0) == 1.0f) {
      ++outside;
      EXPECT_EQ(cpu[0].screen[v], project_point(setup.singh.cameras[0], cpu[0].world[v])) << v;
    } else {
      moved += glm::length(cpu[0].screen[v] - project_point(setup.singh.cameras[0], cpu[0].world[v])) > 0.05f;
    }
  }
  EXPECT_LT(worst, 1e-4);
  EXPECT_GT(outside, clip.size() / 4);
  EXPECT_GT(moved, 100u) << "the widgets really move their vertices";
  EXPECT_TRUE(setup.layout.warnings.empty());
}

TEST(WidgetScenes, AutomaticDestinationsAreOnScreenAndClearOfTheModel) {
  const Scene scene = mug_widgets();
  const std::vector<Mesh> meshes = load_scene_meshes(scene);
  const WidgetSetup setup = widget_setup(scene, meshes);
  // p_m: the model's bounding box under the adjusted default camera.
  const Bounds b = mesh_bounds(meshes[0]);
  glm::vec2 lo(1e9f), hi(-1e9f);
  for (int k = 0; k < 8; ++k) {
    const glm::vec3 p(k & 1 ? b.max.x : b.min.x, k & 2 ? b.max.y : b.min.y, k & 4 ? b.max.z : b.min.z);
    const glm::vec2 s(project_point(setup.singh.cameras[0], p));
    lo = glm::min(lo, s);
    hi = glm::max(hi, s);
  }
  for (size_t k = 0; k < setup.order.size(); ++k) {
    const Widget& w = scene.widgets[static_cast<size_t>(setup.order[k])];
    if (w.type == WidgetKind::Fisheye || w.parent >= 0) continue;
    // p_v: the volume's box under its local camera.
    glm::vec2 vlo(1e9f), vhi(-1e9f);
    const glm::vec3 half = w.volume.box ? w.volume.half_size : glm::vec3(w.volume.r_out);
    for (int c = 0; c < 8; ++c) {
      const glm::vec3 p =
          w.volume.center + glm::vec3(c & 1 ? half.x : -half.x, c & 2 ? half.y : -half.y, c & 4 ? half.z : -half.z);
      const glm::vec2 s(project_point(setup.singh.cameras[k + 1], p));
      vlo = glm::min(vlo, s);
      vhi = glm::max(vhi, s);
    }
    EXPECT_GE(vlo.x, -1.0f) << w.id;
    EXPECT_GE(vlo.y, -1.0f) << w.id;
    EXPECT_LE(vhi.x, 1.0f) << w.id;
    EXPECT_LE(vhi.y, 1.0f) << w.id;
    const bool disjoint = vhi.x <= lo.x || vlo.x >= hi.x || vhi.y <= lo.y || vlo.y >= hi.y;
    EXPECT_TRUE(disjoint) << w.id << " overlaps the model's box";
  }
}

TEST(WidgetScenes, ExrWeightChannelsCoverTheWidgets) {
  Scene scene = mug_widgets();
  scene.output.format = ImageFormat::Exr;
  scene.output.path = "o.exr";
  scene.output.aov_weights = scene.output.aov_dominant = true;
  SceneRenderer renderer(scene, load_scene_meshes(scene), Backend::Auto);
  const Image image = renderer.render(0);
  ASSERT_EQ(image.channels.size(), 5u);  // w0..w3 and the dominant camera
  std::vector<int> drawn(4, 0);
  for (size_t p = 0; p < image.channels[4].values.size(); ++p) {
    const float a = image.rgba[p * 4 + 3];
    float sum = 0.0f;
    for (int i = 0; i < 4; ++i) sum += image.channels[static_cast<size_t>(i)].values[p];
    EXPECT_NEAR(sum, a, 1e-3f) << p;
    const int d = static_cast<int>(image.channels[4].values[p]);
    if (d >= 0) ++drawn[static_cast<size_t>(d)];
  }
  for (int i = 0; i < 4; ++i) EXPECT_GT(drawn[static_cast<size_t>(i)], 20) << "camera " << i << " draws some pixels";
}

}  // namespace
}  // namespace pv
