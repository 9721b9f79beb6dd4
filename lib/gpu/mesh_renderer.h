// polyview gpu: uploads meshes once and draws frames of them with the embedded vertex program;
// also captures the vertex program's clip positions (transform feedback) to check the CPU twin.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "camera/projection.h"
#include "camera/singh.h"
#include "gpu/context.h"
#include "gpu/render_target.h"
#include "image/image.h"
#include "mesh/mesh.h"

namespace pv {

inline constexpr int kMaxLights = PV_MAX_LIGHTS;  // shaders/frame_interface.glsl

struct DirectionalLight {
  glm::vec3 direction{0.0f, 0.0f, 1.0f};  // world unit vector towards the light
  glm::vec3 radiance{1.0f};               // linear RGB color * intensity
};

struct FrameLighting {
  std::vector<DirectionalLight> lights;  // at most kMaxLights
  glm::vec3 ambient{0.1f};               // linear RGB
};

struct DrawItem {
  int mesh = -1;                 // id from MeshRenderer::upload
  glm::mat4 model{1.0f};         // object -> world
  glm::vec3 color{0.8f};         // linear RGB base color
  bool cull_back_faces = false;  // skip triangles facing away (counter-clockwise = front)
};

struct FrameRequest {
  TargetFormat target;
  glm::vec4 background{0.0f};   // linear RGBA, premultiplied; alpha 0 = transparent
  bool read_depth = false;      // fill Image::depth with view depth (Singh: along the master's axis)
  bool singh_weights = false;   // Singh frames: Image::channels "singh.w0".. (interpolated weights times coverage)
  bool singh_dominant = false;  // Singh frames: Image::channels "singh.dominant" (largest weight's index, -1 = none)
};

// Choices of a Singh setup that change its vertex program.
struct SinghOptions {
  bool painted = false;           // read per-vertex painted values (upload's `painted`)
  bool blended_lighting = false;  // Singh's lighting: normals as each vertex's blended camera sees them
};

class MeshRenderer {
 public:
  explicit MeshRenderer(GlContext& context);
  ~MeshRenderer();
  MeshRenderer(const MeshRenderer&) = delete;
  MeshRenderer& operator=(const MeshRenderer&) = delete;

  // Returns the mesh id. `painted`: per vertex, each Singh camera's painted value (or empty: 0).
  int upload(const Mesh& mesh, const std::vector<PvWeights>& painted = {});
  // Replaces an uploaded mesh's painted values (an animated keyframe panorama's weights).
  void set_painted(int mesh, const std::vector<PvWeights>& painted);
  // Singh's cameras for the following frames; setup.x = 0 (the default) draws with the linear
  // camera. The first call for a camera count and blend mode builds their programs.
  void set_singh(const PvSingh& singh, const SinghOptions& options = {});
  // The widgets' volumes for the following frames (set after set_singh, whose cameras are the
  // default camera and the widgets' local cameras, blended as points): the weights then come
  // from the volumes (shaders/widgets.glsl). set_singh again without this ends widget frames.
  void set_widgets(const PvWidgetBlock& widgets);
  Image render(const PvCamera& camera, const FrameLighting& lighting, const std::vector<DrawItem>& items,
               const FrameRequest& request);
  // gl_Position of every vertex of a mesh, as the vertex program computes it.
  std::vector<glm::vec4> capture_clip_positions(int mesh, const glm::mat4& model, const PvCamera& camera);

 private:
  struct GpuMesh {
    GLuint vao = 0, positions = 0, normals = 0, indices = 0, painted = 0;
    GLuint singh_clip = 0, singh_lighting = 0, singh_weights = 0,
           groups = 0;  // the compute pass's output, made on first use
    GLsizei vertex_count = 0, index_count = 0;
  };
  void set_frame_uniforms(const PvCamera& camera, const FrameLighting& lighting);
  void set_draw_uniforms(GLuint program, const glm::mat4& model, const glm::vec3& color);
  const GlApi& gl_;
  struct Programs {
    GLuint draw = 0, feedback = 0, compute = 0;  // compute: Singh's per-vertex pass (0 = linear)
  };
  // The programs of the current setup and these outputs, built on first use.
  const Programs& programs(const FrameRequest& request);
  // Singh's per-vertex compute pass for one draw of `m` (the vertex program reads its results).
  void run_singh_pass(GpuMesh& m, const glm::mat4& model, GLuint compute, const FrameRequest& request);
  void read_singh_outputs(const TargetReadback& extras, Image& image) const;
  std::map<std::string, Programs> programs_;  // by their defines
  PvSingh singh_{};
  SinghOptions singh_options_;
  PvWidgetBlock widgets_{};
  bool use_widgets_ = false;
  GLuint widgets_ubo_ = 0;
  GLuint frame_ubo_ = 0, singh_ubo_ = 0;
  std::vector<GpuMesh> meshes_;
  RenderTarget target_;           // frames, kept at the frame size between renders
  RenderTarget feedback_target_;  // 1x1: transform feedback still needs a complete framebuffer
};

}  // namespace pv
