// polyview gpu: the OpenGL 4.5 core functions polyview calls, as a table of pointers loaded from
// the current context's proc-address function (EGL and OSMesa each have their own).
#pragma once

#include <GL/glcorearb.h>

namespace pv {

// X-macro list: (PFN type suffix, member name), one per line. Add a function here to use it.
// clang-format off
#define PV_GL_FUNCTIONS(X) \
  X(GETSTRING, GetString) \
  X(GETINTEGERV, GetIntegerv) \
  X(GETERROR, GetError) \
  X(ENABLE, Enable) \
  X(DISABLE, Disable) \
  X(CULLFACE, CullFace) \
  X(VIEWPORT, Viewport) \
  X(DEPTHFUNC, DepthFunc) \
  X(FINISH, Finish) \
  X(PIXELSTOREI, PixelStorei) \
  X(READPIXELS, ReadPixels) \
  X(CREATESHADER, CreateShader) \
  X(SHADERSOURCE, ShaderSource) \
  X(COMPILESHADER, CompileShader) \
  X(GETSHADERIV, GetShaderiv) \
  X(GETSHADERINFOLOG, GetShaderInfoLog) \
  X(DELETESHADER, DeleteShader) \
  X(CREATEPROGRAM, CreateProgram) \
  X(ATTACHSHADER, AttachShader) \
  X(LINKPROGRAM, LinkProgram) \
  X(GETPROGRAMIV, GetProgramiv) \
  X(GETPROGRAMINFOLOG, GetProgramInfoLog) \
  X(DELETEPROGRAM, DeleteProgram) \
  X(USEPROGRAM, UseProgram) \
  X(GETUNIFORMLOCATION, GetUniformLocation) \
  X(PROGRAMUNIFORMMATRIX4FV, ProgramUniformMatrix4fv) \
  X(PROGRAMUNIFORMMATRIX3FV, ProgramUniformMatrix3fv) \
  X(PROGRAMUNIFORM4FV, ProgramUniform4fv) \
  X(TRANSFORMFEEDBACKVARYINGS, TransformFeedbackVaryings) \
  X(BEGINTRANSFORMFEEDBACK, BeginTransformFeedback) \
  X(ENDTRANSFORMFEEDBACK, EndTransformFeedback) \
  X(CREATEBUFFERS, CreateBuffers) \
  X(NAMEDBUFFERDATA, NamedBufferData) \
  X(NAMEDBUFFERSUBDATA, NamedBufferSubData) \
  X(GETNAMEDBUFFERSUBDATA, GetNamedBufferSubData) \
  X(BINDBUFFERBASE, BindBufferBase) \
  X(DELETEBUFFERS, DeleteBuffers) \
  X(CREATEVERTEXARRAYS, CreateVertexArrays) \
  X(VERTEXARRAYVERTEXBUFFER, VertexArrayVertexBuffer) \
  X(VERTEXARRAYELEMENTBUFFER, VertexArrayElementBuffer) \
  X(VERTEXARRAYATTRIBFORMAT, VertexArrayAttribFormat) \
  X(VERTEXARRAYATTRIBBINDING, VertexArrayAttribBinding) \
  X(ENABLEVERTEXARRAYATTRIB, EnableVertexArrayAttrib) \
  X(BINDVERTEXARRAY, BindVertexArray) \
  X(DELETEVERTEXARRAYS, DeleteVertexArrays) \
  X(DRAWELEMENTS, DrawElements) \
  X(DRAWARRAYS, DrawArrays) \
  X(CREATEFRAMEBUFFERS, CreateFramebuffers) \
  X(DELETEFRAMEBUFFERS, DeleteFramebuffers) \
  X(CREATERENDERBUFFERS, CreateRenderbuffers) \
  X(DELETERENDERBUFFERS, DeleteRenderbuffers) \
  X(NAMEDRENDERBUFFERSTORAGEMULTISAMPLE, NamedRenderbufferStorageMultisample) \
  X(NAMEDFRAMEBUFFERRENDERBUFFER, NamedFramebufferRenderbuffer) \
  X(CHECKNAMEDFRAMEBUFFERSTATUS, CheckNamedFramebufferStatus) \
  X(BINDFRAMEBUFFER, BindFramebuffer) \
  X(BLITNAMEDFRAMEBUFFER, BlitNamedFramebuffer) \
  X(CLEARNAMEDFRAMEBUFFERFV, ClearNamedFramebufferfv) \
  X(NAMEDFRAMEBUFFERREADBUFFER, NamedFramebufferReadBuffer) \
  X(NAMEDFRAMEBUFFERDRAWBUFFERS, NamedFramebufferDrawBuffers) \
  X(CLEARNAMEDFRAMEBUFFERIV, ClearNamedFramebufferiv) \
  X(CLEARNAMEDFRAMEBUFFERUIV, ClearNamedFramebufferuiv) \
  X(VERTEXATTRIB4F, VertexAttrib4f) \
  X(DISPATCHCOMPUTE, DispatchCompute) \
  X(MEMORYBARRIER, MemoryBarrier) \
  X(PROGRAMUNIFORM1UI, ProgramUniform1ui) \
  X(PROGRAMUNIFORM1I, ProgramUniform1i) \
  X(PROGRAMUNIFORM2F, ProgramUniform2f) \
  X(BINDTEXTUREUNIT, BindTextureUnit) \
  X(CREATETEXTURES, CreateTextures) \
  X(DELETETEXTURES, DeleteTextures) \
  X(TEXTURESTORAGE2D, TextureStorage2D) \
  X(TEXTURESUBIMAGE2D, TextureSubImage2D) \
  X(GENERATETEXTUREMIPMAP, GenerateTextureMipmap) \
  X(TEXTUREPARAMETERI, TextureParameteri) \
  X(GETUNIFORMINDICES, GetUniformIndices) \
  X(GETACTIVEUNIFORMSIV, GetActiveUniformsiv) \
  X(GETUNIFORMBLOCKINDEX, GetUniformBlockIndex) \
  X(GETACTIVEUNIFORMBLOCKIV, GetActiveUniformBlockiv) \
  X(GETATTRIBLOCATION, GetAttribLocation)
// clang-format on

struct GlApi {
#define PV_GL_MEMBER(type, name) PFNGL##type##PROC name = nullptr;
  PV_GL_FUNCTIONS(PV_GL_MEMBER)
#undef PV_GL_MEMBER
};

using GlProcLoader = void* (*)(const char* name);

// Fills every entry; returns the name of the first function the context lacks, or nullptr.
const char* load_gl_api(GlApi& api, GlProcLoader loader);

}  // namespace pv
