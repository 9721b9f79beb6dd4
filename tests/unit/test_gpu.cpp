// The offscreen GL path: each backend makes a 4.5 core context; the vertex program's positions
// equal the CPU twin's; frames have the expected coverage, alpha, background and depth; the
// block Frame and the attribute locations the driver reports are the ones C++ fills and binds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <string>

#include "camera/camera.h"
#include "gpu/context.h"
#include "gpu/embedded_shaders.h"
#include "gpu/mesh_renderer.h"
#include "gpu/program.h"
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

// mesh.vert and mesh.frag built with every Singh and widget input on (or all off: the linear camera).
std::string mesh_defines(bool singh) {
  const char* names[] = {
      "PV_SINGH",       "PV_SINGH_BLENDED_LIGHTING", "PV_SINGH_WEIGHTS", "PV_OUT_WEIGHTS", "PV_WIDGETS",
      "PV_WIDGET_HARD", "PV_SINGH_PAINTED",          "PV_OUT_DEPTH",     "PV_OUT_DOMINANT"};
  std::string d;
  for (int i = 0; i < 9; ++i) d += std::string("#define ") + names[i] + (singh && i < 6 ? " 1\n" : " 0\n");
  return d + "#define PV_SINGH_COUNT 2\n#define PV_SINGH_BLEND 1\n";
}

// The std140 offsets GL gives the members of the block Frame are PvFrame's (frame_interface.glsl
// compiled as C++): the buffer mesh_renderer.cpp uploads is read as the shaders declare it.
TEST_P(GpuTest, FrameBlockLayoutIsPvFrame) {
  auto context = create_gl_context(GetParam());
  const GlApi& gl = context->gl();
  const GLuint program = build_program(gl, shaders::mesh_vert, shaders::mesh_frag, {}, mesh_defines(false));
  const GLuint block = gl.GetUniformBlockIndex(program, "Frame");
  ASSERT_NE(block, GL_INVALID_INDEX);
  GLint size = 0, binding = -1;
  gl.GetActiveUniformBlockiv(program, block, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
  gl.GetActiveUniformBlockiv(program, block, GL_UNIFORM_BLOCK_BINDING, &binding);
  EXPECT_EQ(size, static_cast<GLint>(sizeof(PvFrame)));
  EXPECT_EQ(binding, PV_BINDING_FRAME);
  struct Member {
    const char* name;
    size_t offset;
    GLint array_stride;
  };
  const Member members[] = {
      {"frame.camera.eye", offsetof(PvFrame, camera) + offsetof(PvCamera, eye), 0},
      {"frame.camera.right", offsetof(PvFrame, camera) + offsetof(PvCamera, right), 0},
      {"frame.camera.up", offsetof(PvFrame, camera) + offsetof(PvCamera, up), 0},
      {"frame.camera.forward", offsetof(PvFrame, camera) + offsetof(PvCamera, forward), 0},
      {"frame.camera.lens", offsetof(PvFrame, camera) + offsetof(PvCamera, lens), 0},
      {"frame.camera.cop", offsetof(PvFrame, camera) + offsetof(PvCamera, cop), 0},
      {"frame.camera.viewport", offsetof(PvFrame, camera) + offsetof(PvCamera, viewport), 0},
      {"frame.camera.depth_range", offsetof(PvFrame, camera) + offsetof(PvCamera, depth_range), 0},
      {"frame.light_direction[0]", offsetof(PvFrame, light_direction), 16},
      {"frame.light_radiance[0]", offsetof(PvFrame, light_radiance), 16},
      {"frame.ambient", offsetof(PvFrame, ambient), 0},
      {"frame.counts", offsetof(PvFrame, counts), 0},
  };
  for (const Member& m : members) {
    SCOPED_TRACE(m.name);
    GLuint index = GL_INVALID_INDEX;
    gl.GetUniformIndices(program, 1, &m.name, &index);
    ASSERT_NE(index, GL_INVALID_INDEX);
    GLint offset = -1, stride = -1, in_block = -1;
    gl.GetActiveUniformsiv(program, 1, &index, GL_UNIFORM_OFFSET, &offset);
    gl.GetActiveUniformsiv(program, 1, &index, GL_UNIFORM_ARRAY_STRIDE, &stride);
    gl.GetActiveUniformsiv(program, 1, &index, GL_UNIFORM_BLOCK_INDEX, &in_block);
    EXPECT_EQ(offset, static_cast<GLint>(m.offset));
    EXPECT_EQ(stride, m.array_stride);
    EXPECT_EQ(in_block, static_cast<GLint>(block));
  }
  GLint lights = 0;
  const char* radiance = "frame.light_radiance[0]";
  GLuint index = GL_INVALID_INDEX;
  gl.GetUniformIndices(program, 1, &radiance, &index);
  gl.GetActiveUniformsiv(program, 1, &index, GL_UNIFORM_SIZE, &lights);
  EXPECT_EQ(lights, kMaxLights);
  gl.DeleteProgram(program);
}

// The attribute locations GL reports are the ones mesh_renderer.cpp binds its buffers to.
TEST_P(GpuTest, AttributeLocationsAreTheSharedOnes) {
  auto context = create_gl_context(GetParam());
  const GlApi& gl = context->gl();
  const GLuint program = build_program(gl, shaders::mesh_vert, shaders::mesh_frag, {}, mesh_defines(true));
  EXPECT_EQ(gl.GetAttribLocation(program, "position"), PV_ATTRIB_POSITION);
  EXPECT_EQ(gl.GetAttribLocation(program, "normal"), PV_ATTRIB_NORMAL);
  EXPECT_EQ(gl.GetAttribLocation(program, "singh_clip"), PV_ATTRIB_SINGH_CLIP);
  EXPECT_EQ(gl.GetAttribLocation(program, "blend_rotation"), PV_ATTRIB_BLEND_ROTATION);
  EXPECT_EQ(gl.GetAttribLocation(program, "blend_eye"), PV_ATTRIB_BLEND_EYE);
  for (int k = 0; k < 4; ++k)
    EXPECT_EQ(gl.GetAttribLocation(program, ("weights" + std::to_string(k)).c_str()), PV_ATTRIB_WEIGHTS + k);
  EXPECT_EQ(gl.GetAttribLocation(program, "hard_group"), PV_ATTRIB_HARD_GROUP);
  gl.DeleteProgram(program);
}

INSTANTIATE_TEST_SUITE_P(Backends, GpuTest, ::testing::Values(Backend::Egl, Backend::OSMesa),
                         [](const auto& param_info) { return std::string(enum_name(param_info.param)); });

}  // namespace
}  // namespace pv
