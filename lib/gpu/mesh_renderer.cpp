#include "gpu/mesh_renderer.h"

#include <cstdio>
#include <string>

#include "core/error.h"
#include "gpu/embedded_shaders.h"
#include "gpu/program.h"

namespace pv {
namespace {

void check_gl(const GlApi& gl, const char* stage) {
  const GLenum error = gl.GetError();
  if (error != GL_NO_ERROR) throw RuntimeFailure(std::string("GL error ") + std::to_string(error) + " in " + stage);
}

// Each camera's influence switches and decays as constant arrays (PV_SINGH_CONSTANTS in
// singh.glsl). A change of them builds another program (about 0.1 s), so animating a decay costs
// a compile per frame; positions, radii and intensities stay in the block.
std::string singh_constants(const PvSingh& singh) {
  std::string on = "const bvec3 pv_singh_on[16] = bvec3[](", decays = "const vec2 pv_singh_decays[16] = vec2[](";
  char number[64];
  for (int i = 0; i < kMaxCameras; ++i) {
    const PvInfluence& f = singh.influences[i];
    const char* sep = i ? ", " : "";
    on += std::string(sep) + "bvec3(" + (f.positional.w > 0.5f ? "true" : "false") + ", " +
          (f.directional.w > 0.5f ? "true" : "false") + ", " + (f.painted.w > 0.5f ? "true" : "false") + ")";
    std::snprintf(number, sizeof(number), "%svec2(%.9g, %.9g)", sep, f.positional.z, f.directional.z);
    decays += number;
  }
  return "#define PV_SINGH_CONSTANTS 1\n" + on + ");\n" + decays + ");\n";
}

// Defines of one program (shaders/mesh.vert, mesh.frag). Separate programs from one source:
// with Singh's blend in main(), llvmpipe's vertex stage was 5x slower even when the scene had one
// linear camera, and a run-time camera count kept Mesa from unrolling the camera loops
// (docs/BENCHMARKS.md).
// The widgets' parents as a constant array (PV_WIDGET_CONSTANTS in widgets.glsl), and whether
// any widget is hard (clipping).
std::string widget_constants(const PvWidgetBlock& widgets) {
  std::string parents = "#define PV_WIDGET_CONSTANTS 1\nconst int pv_widget_parent[16] = int[](";
  bool hard = false;
  for (int i = 0; i < kMaxCameras; ++i) {
    parents += (i ? ", " : "") + std::to_string(widgets.volumes[i].relation.x);
    hard = hard || widgets.volumes[i].radii.w > 0.5f;
  }
  return parents + ");\n#define PV_WIDGET_HARD " + (hard ? "1" : "0") + "\n";
}

std::string program_defines(const PvSingh& singh, const SinghOptions& options, const PvWidgetBlock* widgets,
                            const FrameRequest& request) {
  const bool on = singh.setup.x > 0;
  auto define = [](const char* name, int value) {
    return std::string("#define ") + name + " " + std::to_string(value) + "\n";
  };
  std::string d = define("PV_SINGH", on);
  d += define("PV_SINGH_PAINTED", on && options.painted);
  d += define("PV_SINGH_BLENDED_LIGHTING", on && options.blended_lighting);
  d += define("PV_SINGH_WEIGHTS", on && (request.singh_weights || request.singh_dominant));
  d += define("PV_OUT_DEPTH", on && request.read_depth);
  d += define("PV_OUT_DOMINANT", on && request.singh_dominant);
  d += define("PV_OUT_WEIGHTS", on && request.singh_weights);
  if (on)
    d += define("PV_SINGH_COUNT", singh.setup.x) + define("PV_SINGH_BLEND", singh.setup.z) + singh_constants(singh);
  d += define("PV_WIDGETS", on && widgets);
  d += on && widgets ? widget_constants(*widgets) : define("PV_WIDGET_HARD", 0);
  return d;
}

}  // namespace

const MeshRenderer::Programs& MeshRenderer::programs(const FrameRequest& request) {
  const std::string defines = program_defines(singh_, singh_options_, use_widgets_ ? &widgets_ : nullptr, request);
  auto it = programs_.find(defines);
  if (it == programs_.end()) {
    Programs p{build_program(gl_, shaders::mesh_vert, shaders::mesh_frag, {}, defines),
               build_program(gl_, shaders::mesh_vert, nullptr, {"gl_Position"}, defines),
               singh_.setup.x > 0 ? build_compute_program(gl_, shaders::singh_vertices_comp, defines) : 0};
    it = programs_.emplace(defines, p).first;
  }
  return it->second;
}

MeshRenderer::MeshRenderer(GlContext& context)
    : gl_(context.gl()), target_(context.gl()), feedback_target_(context.gl()) {
  gl_.CreateBuffers(1, &frame_ubo_);
  gl_.NamedBufferData(frame_ubo_, sizeof(PvFrame), nullptr, GL_DYNAMIC_DRAW);
  gl_.CreateBuffers(1, &singh_ubo_);
  set_singh(PvSingh{});
  check_gl(gl_, "renderer set-up");
}

MeshRenderer::~MeshRenderer() {
  for (GpuMesh& m : meshes_) {
    const GLuint buffers[] = {m.positions,  m.normals,        m.indices,       m.painted,
                              m.singh_clip, m.singh_lighting, m.singh_weights, m.groups};
    gl_.DeleteBuffers(8, buffers);  // zeros are ignored
    gl_.DeleteVertexArrays(1, &m.vao);
  }
  gl_.DeleteBuffers(1, &frame_ubo_);
  gl_.DeleteBuffers(1, &singh_ubo_);
  if (widgets_ubo_) gl_.DeleteBuffers(1, &widgets_ubo_);
  for (const auto& [defines, p] : programs_) {
    gl_.DeleteProgram(p.draw);
    gl_.DeleteProgram(p.feedback);
    gl_.DeleteProgram(p.compute);
  }
}

int MeshRenderer::upload(const Mesh& mesh, const std::vector<PvWeights>& painted) {
  if (!painted.empty() && painted.size() != mesh.positions.size())
    throw RuntimeFailure("painted values for " + std::to_string(painted.size()) + " vertices, the mesh has " +
                         std::to_string(mesh.positions.size()));
  GpuMesh m;
  m.vertex_count = static_cast<GLsizei>(mesh.positions.size());
  m.index_count = static_cast<GLsizei>(mesh.indices.size());
  GLuint buffers[3];
  gl_.CreateBuffers(3, buffers);
  m.positions = buffers[0];
  m.normals = buffers[1];
  m.indices = buffers[2];
  gl_.NamedBufferData(m.positions, mesh.positions.size() * sizeof(glm::vec3), mesh.positions.data(), GL_STATIC_DRAW);
  gl_.NamedBufferData(m.normals, mesh.normals.size() * sizeof(glm::vec3), mesh.normals.data(), GL_STATIC_DRAW);
  gl_.NamedBufferData(m.indices, mesh.indices.size() * sizeof(uint32_t), mesh.indices.data(), GL_STATIC_DRAW);
  gl_.CreateVertexArrays(1, &m.vao);
  const GLuint sources[][2] = {{PV_ATTRIB_POSITION, m.positions}, {PV_ATTRIB_NORMAL, m.normals}};
  for (const auto& [attrib, buffer] : sources) {
    gl_.VertexArrayVertexBuffer(m.vao, attrib, buffer, 0, sizeof(glm::vec3));
    gl_.VertexArrayAttribFormat(m.vao, attrib, 3, GL_FLOAT, GL_FALSE, 0);
    gl_.VertexArrayAttribBinding(m.vao, attrib, attrib);
    gl_.EnableVertexArrayAttrib(m.vao, attrib);
  }
  if (!painted.empty()) {  // read by Singh's compute pass
    gl_.CreateBuffers(1, &m.painted);
    gl_.NamedBufferData(m.painted, painted.size() * sizeof(PvWeights), painted.data(), GL_STATIC_DRAW);
  }
  gl_.VertexArrayElementBuffer(m.vao, m.indices);
  check_gl(gl_, "mesh upload");
  meshes_.push_back(m);
  return static_cast<int>(meshes_.size()) - 1;
}

void MeshRenderer::set_painted(int mesh, const std::vector<PvWeights>& painted) {
  GpuMesh& m = meshes_.at(static_cast<size_t>(mesh));
  if (painted.size() != static_cast<size_t>(m.vertex_count))
    throw RuntimeFailure("painted values for " + std::to_string(painted.size()) + " vertices, the mesh has " +
                         std::to_string(m.vertex_count));
  if (!m.painted) gl_.CreateBuffers(1, &m.painted);
  gl_.NamedBufferData(m.painted, painted.size() * sizeof(PvWeights), painted.data(), GL_STATIC_DRAW);
  check_gl(gl_, "painted values");
}

void MeshRenderer::set_singh(const PvSingh& singh, const SinghOptions& options) {
  gl_.NamedBufferData(singh_ubo_, sizeof(PvSingh), &singh, GL_DYNAMIC_DRAW);
  singh_ = singh;
  singh_options_ = options;
  use_widgets_ = false;
}

void MeshRenderer::set_widgets(const PvWidgetBlock& widgets) {
  if (!widgets_ubo_) gl_.CreateBuffers(1, &widgets_ubo_);
  gl_.NamedBufferData(widgets_ubo_, sizeof(PvWidgetBlock), &widgets, GL_DYNAMIC_DRAW);
  widgets_ = widgets;
  use_widgets_ = true;
}

namespace {

// A buffer of `bytes`, made on first use; attribute `first`.. of `vao` read it as `count` vec4s
// per vertex, through vertex-buffer binding `first`.
void ensure_attribute_buffer(const GlApi& gl, GLuint vao, GLuint& buffer, GLsizeiptr bytes, GLuint first,
                             GLuint count) {
  if (buffer) return;
  gl.CreateBuffers(1, &buffer);
  gl.NamedBufferData(buffer, bytes, nullptr, GL_DYNAMIC_COPY);
  if (count == 0) return;
  gl.VertexArrayVertexBuffer(vao, first, buffer, 0, static_cast<GLsizei>(count * sizeof(glm::vec4)));
  for (GLuint k = 0; k < count; ++k) {
    gl.VertexArrayAttribFormat(vao, first + k, 4, GL_FLOAT, GL_FALSE, k * sizeof(glm::vec4));
    gl.VertexArrayAttribBinding(vao, first + k, first);
    gl.EnableVertexArrayAttrib(vao, first + k);
  }
}

}  // namespace

void MeshRenderer::run_singh_pass(GpuMesh& m, const glm::mat4& model, GLuint compute, const FrameRequest& request) {
  const GLsizeiptr n = m.vertex_count;
  ensure_attribute_buffer(gl_, m.vao, m.singh_clip, n * 16, PV_ATTRIB_SINGH_CLIP, 1);
  // The blended rotation (blended lighting), then the facing eye.
  static_assert(PV_ATTRIB_BLEND_EYE == PV_ATTRIB_BLEND_ROTATION + 1, "one buffer holds both, interleaved");
  ensure_attribute_buffer(gl_, m.vao, m.singh_lighting, n * 32, PV_ATTRIB_BLEND_ROTATION, 2);
  if (request.singh_weights || request.singh_dominant)
    ensure_attribute_buffer(gl_, m.vao, m.singh_weights, n * 64, PV_ATTRIB_WEIGHTS, 4);
  if (use_widgets_ && !m.groups) {  // one float per vertex
    constexpr GLuint group = PV_ATTRIB_HARD_GROUP;
    gl_.CreateBuffers(1, &m.groups);
    gl_.NamedBufferData(m.groups, n * 4, nullptr, GL_DYNAMIC_COPY);
    gl_.VertexArrayVertexBuffer(m.vao, group, m.groups, 0, sizeof(float));
    gl_.VertexArrayAttribFormat(m.vao, group, 1, GL_FLOAT, GL_FALSE, 0);
    gl_.VertexArrayAttribBinding(m.vao, group, group);
    gl_.EnableVertexArrayAttrib(m.vao, group);
  }
  if (singh_options_.painted && !m.painted) {  // a mesh uploaded without paint paints 0
    const std::vector<PvWeights> zero(static_cast<size_t>(n), glsl::pv_zero_weights());
    gl_.CreateBuffers(1, &m.painted);
    gl_.NamedBufferData(m.painted, n * 64, zero.data(), GL_STATIC_DRAW);
  }
  gl_.UseProgram(compute);
  gl_.ProgramUniformMatrix4fv(compute, gl_.GetUniformLocation(compute, "model"), 1, GL_FALSE, &model[0][0]);
  gl_.ProgramUniform1ui(compute, gl_.GetUniformLocation(compute, "vertex_count"), static_cast<GLuint>(n));
  GLuint buffers[PV_SSBO_COUNT] = {};
  buffers[PV_SSBO_POSITIONS] = m.positions;
  buffers[PV_SSBO_PAINTED] = m.painted;
  buffers[PV_SSBO_CLIP] = m.singh_clip;
  buffers[PV_SSBO_LIGHTING] = m.singh_lighting;
  buffers[PV_SSBO_WEIGHTS] = m.singh_weights;
  buffers[PV_SSBO_GROUPS] = m.groups;
  for (GLuint k = 0; k < PV_SSBO_COUNT; ++k)
    if (buffers[k]) gl_.BindBufferBase(GL_SHADER_STORAGE_BUFFER, k, buffers[k]);
  gl_.DispatchCompute(static_cast<GLuint>((n + 63) / 64), 1, 1);
  gl_.MemoryBarrier(GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT);
}

void MeshRenderer::set_frame_uniforms(const PvCamera& camera, const FrameLighting& lighting) {
  PvFrame u{};
  u.camera = camera;
  const int n = static_cast<int>(std::min<size_t>(lighting.lights.size(), kMaxLights));
  for (int i = 0; i < n; ++i) {
    u.light_direction[i] = glm::vec4(glm::normalize(lighting.lights[i].direction), 0.0f);
    u.light_radiance[i] = glm::vec4(lighting.lights[i].radiance, 0.0f);
  }
  u.ambient = glm::vec4(lighting.ambient, 0.0f);
  u.counts = glm::ivec4(n, 0, 0, 0);
  gl_.NamedBufferSubData(frame_ubo_, 0, sizeof(u), &u);
  gl_.BindBufferBase(GL_UNIFORM_BUFFER, PV_BINDING_FRAME, frame_ubo_);
  gl_.BindBufferBase(GL_UNIFORM_BUFFER, PV_BINDING_SINGH, singh_ubo_);
  if (widgets_ubo_) gl_.BindBufferBase(GL_UNIFORM_BUFFER, PV_BINDING_WIDGETS, widgets_ubo_);
}

void MeshRenderer::set_draw_uniforms(GLuint program, const glm::mat4& model, const glm::vec3& color) {
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(model)));
  gl_.ProgramUniformMatrix4fv(program, gl_.GetUniformLocation(program, "model"), 1, GL_FALSE, &model[0][0]);
  gl_.ProgramUniformMatrix3fv(program, gl_.GetUniformLocation(program, "normal_matrix"), 1, GL_FALSE,
                              &normal_matrix[0][0]);
  const GLint color_location = gl_.GetUniformLocation(program, "base_color");
  if (color_location >= 0) {
    const glm::vec4 c(color, 1.0f);
    gl_.ProgramUniform4fv(program, color_location, 1, &c[0]);
  }
}

Image MeshRenderer::render(const PvCamera& camera, const FrameLighting& lighting, const std::vector<DrawItem>& items,
                           const FrameRequest& request) {
  const bool singh = singh_.setup.x > 0;
  TargetFormat format = request.target;
  format.depth_bits = singh && request.read_depth;
  format.depth_clear = camera.lens.w;  // the background reports the far distance
  format.dominant = singh && request.singh_dominant;
  format.weights = singh && request.singh_weights;
  target_.begin(format, &request.background[0]);
  set_frame_uniforms(camera, lighting);
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LESS);
  gl_.Enable(GL_MULTISAMPLE);
  gl_.CullFace(GL_BACK);
  const Programs& p = programs(request);
  const GLuint program = p.draw;
  for (const DrawItem& item : items) {
    GpuMesh& m = meshes_.at(static_cast<size_t>(item.mesh));
    if (singh) run_singh_pass(m, item.model, p.compute, request);
    gl_.UseProgram(program);
    set_draw_uniforms(program, item.model, item.color);
    if (item.cull_back_faces)
      gl_.Enable(GL_CULL_FACE);
    else
      gl_.Disable(GL_CULL_FACE);
    gl_.BindVertexArray(m.vao);
    gl_.DrawElements(GL_TRIANGLES, m.index_count, GL_UNSIGNED_INT, nullptr);
  }
  check_gl(gl_, "drawing");
  Image image;
  TargetReadback extras;
  target_.read(image, request.read_depth && !singh, extras);
  if (request.read_depth && !singh) {
    const std::vector<float>& screen_depth = extras.screen_depth;
    image.depth.resize(screen_depth.size());
    const float far = camera.lens.w;
    for (size_t i = 0; i < screen_depth.size(); ++i) {
      // Background (z_s = 1 after the clear) reports the far distance.
      image.depth[i] = screen_depth[i] >= 1.0f ? far : glsl::pv_view_depth_from_screen(camera, screen_depth[i]);
    }
  }
  if (singh) read_singh_outputs(extras, image);
  return image;
}

// Singh's depth can't be inverted from z_s (each vertex has its own camera and depth range), so
// the fragment stage writes the depth along the master's axis; weights and the dominant camera
// become named channels.
void MeshRenderer::read_singh_outputs(const TargetReadback& extras, Image& image) const {
  image.depth = extras.view_depth;
  if (!extras.weights[0].empty()) {
    for (int i = 0; i < singh_.setup.x; ++i) {
      const std::vector<float>& rgba = extras.weights[i / 4];
      ImageChannel c{"singh.w" + std::to_string(i), std::vector<float>(rgba.size() / 4)};
      for (size_t p = 0; p < c.values.size(); ++p) c.values[p] = rgba[p * 4 + static_cast<size_t>(i % 4)];
      image.channels.push_back(std::move(c));
    }
  }
  if (!extras.dominant.empty())
    image.channels.push_back({"singh.dominant", std::vector<float>(extras.dominant.begin(), extras.dominant.end())});
}

std::vector<glm::vec4> MeshRenderer::capture_clip_positions(int mesh, const glm::mat4& model, const PvCamera& camera) {
  GpuMesh& m = meshes_.at(static_cast<size_t>(mesh));
  GLuint buffer = 0;
  gl_.CreateBuffers(1, &buffer);
  gl_.NamedBufferData(buffer, m.vertex_count * sizeof(glm::vec4), nullptr, GL_STATIC_READ);
  // Draws need a complete framebuffer even with rasterization off (EGL surfaceless has none).
  const float clear[4] = {0, 0, 0, 0};
  feedback_target_.begin({1, 1, 1, false}, clear);
  set_frame_uniforms(camera, FrameLighting{});
  const Programs& p = programs(FrameRequest{});
  if (singh_.setup.x > 0) run_singh_pass(m, model, p.compute, FrameRequest{});
  const GLuint program = p.feedback;
  set_draw_uniforms(program, model, glm::vec3(1.0f));
  gl_.UseProgram(program);
  gl_.BindVertexArray(m.vao);
  gl_.BindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffer);
  gl_.Enable(GL_RASTERIZER_DISCARD);
  gl_.BeginTransformFeedback(GL_POINTS);
  gl_.DrawArrays(GL_POINTS, 0, m.vertex_count);
  gl_.EndTransformFeedback();
  gl_.Disable(GL_RASTERIZER_DISCARD);
  std::vector<glm::vec4> clip(static_cast<size_t>(m.vertex_count));
  gl_.GetNamedBufferSubData(buffer, 0, clip.size() * sizeof(glm::vec4), clip.data());
  gl_.DeleteBuffers(1, &buffer);
  check_gl(gl_, "transform feedback");
  return clip;
}

}  // namespace pv
