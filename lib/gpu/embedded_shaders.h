// polyview gpu: the GLSL sources of shaders/, embedded at build time by shaders/embed_shaders.cmake.
// Each is the file's text without a #version line; program.cpp prepends it and the shared header.
#pragma once

namespace pv::shaders {
extern const char* const projection_glsl;  // shared projection math (also compiled as C++)
extern const char* const
    frame_interface_glsl;               // the block Frame, light count, bindings, attribute locations (also C++)
extern const char* const singh_glsl;    // shared Singh blend math (also compiled as C++)
extern const char* const widgets_glsl;  // shared widget volumes and weights (also compiled as C++)
extern const char* const mesh_vert;
extern const char* const mesh_frag;
extern const char* const singh_vertices_comp;  // Singh's per-vertex compute pass
extern const char* const pano_mapping_glsl;    // shared panorama direction -> texture mapping (also compiled as C++)
extern const char* const dewarp_vert;          // full-viewport triangle of the panorama dewarp
extern const char* const dewarp_frag;          // the dewarp's per-pixel panorama lookup
}  // namespace pv::shaders
