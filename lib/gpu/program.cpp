#include "gpu/program.h"

#include <iterator>

#include "core/error.h"
#include "gpu/embedded_shaders.h"

namespace pv {
namespace {

GLuint compile_stage(const GlApi& gl, GLenum stage, const char* body, const char* stage_name,
                     const std::string& defines) {
  const char* parts[] = {"#version 450 core\n#define PV_FN\n",
                         defines.c_str(),
                         "\n",
                         shaders::projection_glsl,
                         "\n",
                         shaders::frame_interface_glsl,
                         "\n",
                         shaders::singh_glsl,
                         "\n",
                         shaders::widgets_glsl,
                         "\n#line 1 1\n",
                         body};
  const GLuint shader = gl.CreateShader(stage);
  gl.ShaderSource(shader, static_cast<GLsizei>(std::size(parts)), parts, nullptr);
  gl.CompileShader(shader);
  GLint ok = GL_FALSE;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return shader;
  char log[4096] = {0};
  gl.GetShaderInfoLog(shader, sizeof(log), nullptr, log);
  gl.DeleteShader(shader);
  throw RuntimeFailure(std::string("compiling the ") + stage_name + " shader failed: " + log);
}

GLuint checked_link(const GlApi& gl, GLuint program);

}  // namespace

GLuint build_program(const GlApi& gl, const char* vertex_source, const char* fragment_source,
                     const std::vector<const char*>& feedback_varyings, const std::string& defines) {
  const GLuint vs = compile_stage(gl, GL_VERTEX_SHADER, vertex_source, "vertex", defines);
  const GLuint fs = fragment_source ? compile_stage(gl, GL_FRAGMENT_SHADER, fragment_source, "fragment", defines) : 0;
  const GLuint program = gl.CreateProgram();
  gl.AttachShader(program, vs);
  if (fs) gl.AttachShader(program, fs);
  if (!feedback_varyings.empty()) {
    gl.TransformFeedbackVaryings(program, static_cast<GLsizei>(feedback_varyings.size()), feedback_varyings.data(),
                                 GL_INTERLEAVED_ATTRIBS);
  }
  gl.LinkProgram(program);
  gl.DeleteShader(vs);
  if (fs) gl.DeleteShader(fs);
  return checked_link(gl, program);
}

GLuint build_compute_program(const GlApi& gl, const char* source, const std::string& defines) {
  const GLuint cs = compile_stage(gl, GL_COMPUTE_SHADER, source, "compute", defines);
  const GLuint program = gl.CreateProgram();
  gl.AttachShader(program, cs);
  gl.LinkProgram(program);
  gl.DeleteShader(cs);
  return checked_link(gl, program);
}

namespace {

GLuint checked_link(const GlApi& gl, GLuint program) {
  GLint ok = GL_FALSE;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok == GL_TRUE) return program;
  char log[4096] = {0};
  gl.GetProgramInfoLog(program, sizeof(log), nullptr, log);
  gl.DeleteProgram(program);
  throw RuntimeFailure(std::string("linking a shader program failed: ") + log);
}

}  // namespace
}  // namespace pv
