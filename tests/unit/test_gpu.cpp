// The offscreen GL path: each backend makes a 4.5 core context; the vertex program's positions
// equal the CPU twin's; frames have the expected coverage, alpha, background and depth.
#include <gtest/gtest.h>

#include <cmath>

#include "camera/camera.h"
#include "gpu/context.h"
#include "gpu/mesh_renderer.h"
#include "mesh/mesh.h"

namespace pv {
namespace {

class GpuTest : public ::testing::TestWithParam<Backend> {};

PvCamera test_camera(float aspect, Viewport viewport = {}) {
  LinearCamera c;
  c.eye = {0.3f, 0.4f, 4.0f};
  c.center = {0.0f, 0.0f, 0.0f};
  c.fov_y = 40.0f;
  c.near = 0.5f;
  c.far = 20.0f;
  c.cop = {0.05f, -0.1f};
  return make_gpu_camera(c, aspect, viewport);
}

TEST_P(GpuTest, ContextIsOpenGL45Core) {
  const auto context = create_gl_context(GetParam());
  const ContextInfo& info = context->info();
  EXPECT_NE(info.version.find("4.5"), std::string::npos) << info.version;
  EXPECT_FALSE(info.renderer.empty());
  EXPECT_GE(info.max_samples, 4);
  if (GetParam() == Backend::OSMesa)
    EXPECT_EQ(info.backend, "osmesa");
  else
    EXPECT_EQ(info.backend.rfind("egl", 0), 0u);
}

TEST_P(GpuTest, VertexProgramMatchesCpuTwin) {
  auto context = create_gl_context(GetParam());
  MeshRenderer renderer(*context);
  const Mesh mesh = make_sphere(32, 16);
  ASSERT_GT(mesh.positions.size(), 400u);
  const int id = renderer.upload(mesh);
  const glm::mat4 model = glm::mat4(glm::vec4(0.8f, 0, 0, 0), glm::vec4(0, 1.1f, 0, 0), glm::vec4(0, 0, 1, 0),
                                    glm::vec4(0.2f, -0.1f, 0.3f, 1));
  const PvCamera camera = test_camera(1.5f, Viewport{0.9f, -0.8f, 0.05f, 0.1f, 0.1f, 0.8f});
  const std::vector<glm::vec4> clip = renderer.capture_clip_positions(id, model, camera);
  ASSERT_EQ(clip.size(), mesh.positions.size());
  double worst = 0.0;
  for (size_t i = 0; i < clip.size(); ++i) {
    const glm::vec3 gpu = glsl::pv_screen_from_clip(clip[i]);
    const glm::vec3 cpu = project_point(camera, glm::vec3(model * glm::vec4(mesh.positions[i], 1.0f)));
    worst = std::max<double>(worst, glm::length(gpu - cpu));
  }
  // Same source, same float math; only fused multiply-adds may differ.
  EXPECT_LT(worst, 1e-5) << "largest CPU/GPU difference in canonical units";
}

TEST_P(GpuTest, RendersCoverageAlphaAndDepth) {
  auto context = create_gl_context(GetParam());
  MeshRenderer renderer(*context);
  const int id = renderer.upload(make_sphere());
  FrameRequest request;
  request.target = {96, 64, 4, false};
  request.background = glm::vec4(0.0f);  // transparent
  request.read_depth = true;
  LinearCamera cam;
  cam.eye = {0, 0, 4};
  cam.fov_y = 45.0f;
  const PvCamera camera = make_gpu_camera(cam, 1.5f);
  FrameLighting lighting;
  lighting.lights = {{glm::vec3(0, 0, 1), glm::vec3(1.0f)}};
  lighting.ambient = glm::vec3(0.0f);
  const Image image = renderer.render(camera, lighting, {{id, glm::mat4(1.0f), glm::vec3(1.0f, 0.5f, 0.25f)}}, request);
  ASSERT_EQ(image.width, 96);
  ASSERT_EQ(image.height, 64);
  auto at = [&](int x, int y, int c) { return image.rgba[(static_cast<size_t>(y) * 96 + x) * 4 + c]; };
  // Center: the sphere lit head-on (n = l = h), opaque, at depth 3 (eye at 4, radius 1):
  // color * 1 (diffuse) + 0.08 (highlight) per channel, linear, unclamped in RGBA16F.
  EXPECT_NEAR(at(48, 32, 3), 1.0f, 1e-3f);
  EXPECT_NEAR(at(48, 32, 0), 1.0f + 0.08f, 0.01f);
  EXPECT_NEAR(at(48, 32, 1), 0.5f + 0.08f, 0.01f);
  EXPECT_NEAR(at(48, 32, 2), 0.25f + 0.08f, 0.01f);
  EXPECT_NEAR(image.depth[32 * 96 + 48], 3.0f, 0.01f);
  // Corner: transparent background, far depth.
  EXPECT_EQ(at(0, 0, 3), 0.0f);
  EXPECT_FLOAT_EQ(image.depth[0], cam.far);
  // The silhouette: projected radius = 1/sqrt(15) / tan(22.5 deg) of the half-height; some edge
  // pixels are partly covered (MSAA alpha strictly between 0 and 1).
  int partial = 0, covered = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 96; ++x) {
      const float a = at(x, y, 3);
      if (a > 0.0f && a < 1.0f) ++partial;
      if (a > 0.5f) ++covered;
    }
  EXPECT_GT(partial, 20);
  const double radius_px = 32.0 * (1.0 / std::sqrt(15.0)) / std::tan(glm::radians(22.5));
  EXPECT_NEAR(covered, M_PI * radius_px * radius_px, 0.05 * M_PI * radius_px * radius_px);
}

INSTANTIATE_TEST_SUITE_P(Backends, GpuTest, ::testing::Values(Backend::Egl, Backend::OSMesa),
                         [](const auto& param_info) { return std::string(backend_name(param_info.param)); });

}  // namespace
}  // namespace pv
