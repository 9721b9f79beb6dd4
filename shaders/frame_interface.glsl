// polyview shared GPU interface of the mesh programs: the uniform block "Frame", the light count,
// the uniform-block bindings and the vertex attribute locations, written once. Compiled as GLSL
// after projection.glsl (program.cpp) and as C++ with GLM (lib/camera/projection.h), like it, so
// that mesh_renderer.cpp fills the block and binds the buffers with these very names and numbers.

#define PV_MAX_LIGHTS 8

// Uniform-block bindings: Frame here, Singh in singh.glsl, Widgets in widgets.glsl.
#define PV_BINDING_FRAME 0
#define PV_BINDING_SINGH 1
#define PV_BINDING_WIDGETS 2

// Storage-buffer bindings of Singh's compute pass (singh_vertices.comp): its input and outputs.
#define PV_SSBO_POSITIONS 0  // float xyz per vertex, object space
#define PV_SSBO_PAINTED 1    // 4 vec4 per vertex: painted weights of cameras 0-3 .. 12-15
#define PV_SSBO_CLIP 2       // vec4 per vertex: clip coordinates (read back as PV_ATTRIB_SINGH_CLIP)
#define PV_SSBO_LIGHTING 3   // 2 vec4 per vertex: blended rotation, blended eye
#define PV_SSBO_WEIGHTS 4    // 4 vec4 per vertex: w_0..w_15
#define PV_SSBO_GROUPS 5     // float per vertex: its clipping camera, 0 = none
#define PV_SSBO_COUNT 6

// Vertex attribute locations of mesh.vert. The mesh's own (upload) and the outputs of Singh's
// compute pass (singh_vertices.comp) that the vertex program reads.
#define PV_ATTRIB_POSITION 0        // vec3, object space
#define PV_ATTRIB_NORMAL 1          // vec3, object space
#define PV_ATTRIB_SINGH_CLIP 2      // vec4, clip coordinates of Singh's blend
#define PV_ATTRIB_BLEND_ROTATION 3  // vec4, the blended rotation; the blended eye follows it
#define PV_ATTRIB_BLEND_EYE 4       // vec4, xyz = the blended eye (world)
#define PV_ATTRIB_WEIGHTS 5         // 4 vec4s (locations 5..8): w_0..w_15
#define PV_ATTRIB_HARD_GROUP 9      // float, the clipping camera that draws the vertex (0 = none)

// The uniform data of a frame (std140: vec4 members only).
struct PvFrame {
  PvCamera camera;                         // the linear camera of this frame (Singh: the master)
  vec4 light_direction[PV_MAX_LIGHTS];     // world unit vectors towards each light; w unused
  vec4 light_radiance[PV_MAX_LIGHTS];      // linear RGB color * intensity; w unused
  vec4 ambient;                            // linear RGB ambient term
  ivec4 counts;                            // x = number of lights in use
};

#ifndef __cplusplus
layout(std140, binding = PV_BINDING_FRAME) uniform Frame {
  PvFrame frame;
};
#endif
