// Singh's blend on the GPU equals its CPU twin: the same shaders/singh.glsl runs in a vertex
// program (captured with transform feedback) and in C++, on a mesh seen by several cameras
// with every kind of influence, in both blend modes.
#include <gtest/gtest.h>

#include "camera/singh.h"
#include "gpu/context.h"
#include "gpu/program.h"
#include "mesh/mesh.h"
#include "render/painted_weights.h"
#include "render/scene_renderer.h"
#include "render/singh_setup.h"
#include "scene/scene.h"
#include "symmetric_eigen.h"

#include <filesystem>

namespace pv {
namespace {

// A vertex program that outputs canonical screen space (x_s, y_s, z_s, 1) of each vertex, through
// the block "Singh" that singh.glsl declares.
const char* kVertex = R"(
layout(location = 0) in vec3 position;
void main() {
  gl_Position = vec4(pv_screen_from_clip(pv_singh_clip(position, pv_zero_weights())), 1.0f);
}
)";

struct CameraRig {
  std::array<PvCamera, kMaxCameras> cameras{};
  std::array<PvInfluence, kMaxCameras> influences{};
  int n = 0;
};

CameraRig three_cameras() {
  CameraRig s;
  auto add = [&](glm::vec3 eye, glm::vec3 center, float fov, Viewport v, PvInfluence f) {
    LinearCamera c;
    c.eye = eye;
    c.center = center;
    c.fov_y = fov;
    c.near = 0.1f;
    c.far = 30.0f;
    s.cameras[s.n] = make_gpu_camera(c, 1.5f, v);
    f.center = glm::vec4(center, f.center.w);
    s.influences[s.n++] = f;
  };
  add({0, 0.5f, 4}, {0, 0, 0}, 40, {0.5f, 1, -0.5f, 0, 0, 1}, {{0, 0, 0, 0.2f}, {1, 1.5f, 2, 1}, {1, 1, 1, 1}, {}});
  add({3.5f, 1, 2}, {0, 0, 0}, 50, {0.5f, 1, 0.5f, 0, 0.1f, 0.9f},
      {{0, 0, 0, 0.1f}, {0, 0, 0, 0}, {2, 0.8f, 1.5f, 1}, {}});
  add({0.2f, 0.3f, 1.8f}, {0.3f, 0.4f, 0.5f}, 25, {-0.4f, 0.4f, 0.2f, 0.3f, 0, 0.5f},
      {{0, 0, 0, 0}, {3, 0.5f, 1, 1}, {}, {}});
  return s;
}

class SinghGpuTest : public ::testing::TestWithParam<int> {};  // 0 camera blend, 1 point blend

TEST_P(SinghGpuTest, VertexProgramMatchesCpuTwin) {
  const int mode = GetParam();
  auto context = create_gl_context(Backend::Auto);
  const GlApi& gl = context->gl();
  const GLuint program = build_program(gl, kVertex, nullptr, {"gl_Position"});
  const Mesh mesh = make_sphere(48, 24);
  const CameraRig s = three_cameras();
  PvSingh block{};
  for (int i = 0; i < s.n; ++i) {
    block.cameras[i] = s.cameras[i];
    block.influences[i] = s.influences[i];
    block.rotations[i] = camera_rotation(s.cameras[i]);
  }
  block.setup = {s.n, 0, mode, 0};
  GLuint buffers[3], vao = 0, fbo = 0, rb = 0;
  gl.CreateBuffers(3, buffers);
  gl.NamedBufferData(buffers[0], sizeof(block), &block, GL_STATIC_DRAW);
  gl.NamedBufferData(buffers[1], mesh.positions.size() * sizeof(glm::vec3), mesh.positions.data(), GL_STATIC_DRAW);
  gl.NamedBufferData(buffers[2], mesh.positions.size() * sizeof(glm::vec4), nullptr, GL_STATIC_READ);
  gl.CreateVertexArrays(1, &vao);
  gl.VertexArrayVertexBuffer(vao, 0, buffers[1], 0, sizeof(glm::vec3));
  gl.VertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, 0);
  gl.VertexArrayAttribBinding(vao, 0, 0);
  gl.EnableVertexArrayAttrib(vao, 0);
  // A complete framebuffer: EGL surfaceless has no default one, and draws need one.
  gl.CreateRenderbuffers(1, &rb);
  gl.NamedRenderbufferStorageMultisample(rb, 0, GL_RGBA8, 1, 1);
  gl.CreateFramebuffers(1, &fbo);
  gl.NamedFramebufferRenderbuffer(fbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.UseProgram(program);
  gl.BindBufferBase(GL_UNIFORM_BUFFER, 1, buffers[0]);
  gl.BindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffers[2]);
  gl.BindVertexArray(vao);
  gl.Enable(GL_RASTERIZER_DISCARD);
  gl.BeginTransformFeedback(GL_POINTS);
  gl.DrawArrays(GL_POINTS, 0, static_cast<GLsizei>(mesh.positions.size()));
  gl.EndTransformFeedback();
  std::vector<glm::vec4> gpu(mesh.positions.size());
  gl.GetNamedBufferSubData(buffers[2], 0, gpu.size() * sizeof(glm::vec4), gpu.data());
  ASSERT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));

  double worst = 0.0;
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    const glm::vec3 p = mesh.positions[v];
    // The CPU twin taken apart: weights from camera_weights, then the blend of the mode.
    const PvWeights w = camera_weights(s.cameras, s.influences, s.n, 0, p);
    const glm::vec3 cpu =
        mode == 0 ? project_point(glsl::pv_blend_cameras(block, w), p) : glsl::pv_blend_points(block, w, p);
    worst = std::max<double>(worst, glm::length(glm::vec3(gpu[v]) - cpu));
  }
  EXPECT_LT(worst, 1e-4) << "largest CPU/GPU difference in canonical units";
  // The cameras really disagree on these points, so agreement is not trivial.
  const glm::vec3 p0 = mesh.positions[mesh.positions.size() / 3];
  EXPECT_GT(glm::length(project_point(s.cameras[0], p0) - project_point(s.cameras[1], p0)), 0.1f);
}

// Whether the camera blend's rotation at p is ill-conditioned: M = sum w_i q_i q_i^T has two
// nearly equal largest eigenvalues (lambda_2 > 0.9 lambda_1: cameras turned far apart with
// similar weights, as in Case study II's cube), so its principal eigenvector turns by a visible
// amount with float rounding in another order (GPU vs CPU); docs/CONVENTIONS.md states the limit.
bool ill_conditioned_rotation(const PvSingh& singh, glm::vec3 p, const PvWeights& painted) {
  const PvWeights w = glsl::pv_singh_weights(singh, p, painted);
  const test::Eigen4 e = test::symmetric_eigen(glsl::pv_rotation_moment(singh, w));
  return e.values[1] > 0.9 * e.values[0];
}

// The renderer's own vertex program (shaders/mesh.vert) on every Singh scene in scenes/,
// in both blend modes, against the CPU twin that `polyview project` uses. Skipped: vertices
// where the camera blend is ill-conditioned (above).
TEST(SinghScenes, MeshVertexProgramMatchesCpuTwin) {
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(POLYVIEW_SOURCE_DIR) + "/scenes")) {
    if (entry.path().extension() != ".json" || entry.path().filename() == "schema.json") continue;
    Scene scene = load_scene(entry.path());
    if (scene.cameras.empty()) continue;
    ++scenes;
    const std::vector<Mesh> meshes = load_scene_meshes(scene);
    for (BlendMode mode : {BlendMode::Camera, BlendMode::Points}) {
      scene.blend = mode;
      SceneRenderer renderer(scene, meshes, Backend::Auto);
      const PvSingh singh = singh_uniforms(scene);
      double worst = 0.0;
      size_t ill_conditioned = 0, vertices = 0;
      for (size_t m = 0; m < meshes.size(); ++m) {
        const glm::mat4& model = scene.meshes[m].transform;
        vertices += meshes[m].positions.size();
        const std::vector<PvWeights> painted = painted_values(scene, meshes[m]);
        const auto clip =
            renderer.mesh_renderer().capture_clip_positions(renderer.mesh_ids()[m], model, scene_gpu_camera(scene));
        for (size_t v = 0; v < clip.size(); ++v) {
          const glm::vec3 world(model * glm::vec4(meshes[m].positions[v], 1.0f));
          const PvWeights paint = painted.empty() ? glsl::pv_zero_weights() : painted[v];
          if (mode == BlendMode::Camera && ill_conditioned_rotation(singh, world, paint)) {
            ++ill_conditioned;
            continue;
          }
          const glm::vec4 cpu_clip = glsl::pv_singh_clip(singh, world, paint);
          const glm::vec3 cpu = glsl::pv_screen_from_clip(cpu_clip);
          // Canonical positions where they mean something: in front of the camera and near the
          // image. Elsewhere (behind, or at w ~ 0 where the divide amplifies float rounding;
          // GL clips those) the clip coordinates must agree, relative to their size.
          if (cpu_clip.w > 1e-3f && std::abs(cpu.x) <= 2.0f && std::abs(cpu.y) <= 2.0f) {
            worst = std::max<double>(worst, glm::length(glsl::pv_screen_from_clip(clip[v]) - cpu));
          } else {
            const double scale = std::max(1.0f, glm::length(cpu_clip));
            worst = std::max<double>(worst, glm::length(clip[v] - cpu_clip) / scale);
          }
        }
      }
      EXPECT_LT(worst, 1e-4) << entry.path() << (mode == BlendMode::Camera ? " camera" : " points");
      EXPECT_LT(ill_conditioned, vertices) << entry.path() << ": some vertices must be compared";
    }
  }
  EXPECT_GE(scenes, 1);
}

INSTANTIATE_TEST_SUITE_P(Modes, SinghGpuTest, ::testing::Values(0, 1),
                         [](const auto& param_info) { return param_info.param == 0 ? "camera" : "points"; });

}  // namespace
}  // namespace pv
