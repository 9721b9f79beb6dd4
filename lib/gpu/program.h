// polyview gpu: compiling and linking the embedded shader programs, with the shared projection
// header prepended so the vertex program and the CPU twin use the same functions.
#pragma once

#include <string>
#include <vector>

#include "gpu/gl_api.h"

namespace pv {

// Builds "#version 450 core" + projection.glsl + singh.glsl + the stage source for each stage; throws
// RuntimeFailure with the driver's log on a compile or link error. `feedback_varyings`, when
// given, are captured by transform feedback (interleaved) and set before linking.
// `defines` ("#define NAME VALUE" lines) go before the shared headers.
GLuint build_program(const GlApi& gl, const char* vertex_source, const char* fragment_source,
                     const std::vector<const char*>& feedback_varyings = {}, const std::string& defines = "");

// The compute program of `source`, with the same prepended headers and defines.
GLuint build_compute_program(const GlApi& gl, const char* source, const std::string& defines = "");

}  // namespace pv
