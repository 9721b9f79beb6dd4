// Singh's per-vertex stage as a compute pass, run on the GPU before each draw of a mesh: every
// vertex's weights and blended clip position (singh.glsl), once per vertex. The draw's vertex
// program (mesh.vert) reads the results as attributes. Why not in the vertex program itself:
// llvmpipe runs vertex programs on one thread and shades a vertex again whenever its small
// vertex cache misses, while compute work is spread over all cores (docs/BENCHMARKS.md).
// Defines as mesh.vert's (PV_SINGH_COUNT, PV_SINGH_BLEND, PV_SINGH_PAINTED,
// PV_SINGH_BLENDED_LIGHTING, PV_SINGH_WEIGHTS), and PV_WIDGETS: the weights come from the
// widgets' volumes (widgets.glsl) instead of Singh's influences; PV_WIDGET_HARD: clipping
// widgets, each vertex's hard group goes to the buffer Groups.

layout(local_size_x = 64) in;

// Bindings and layouts: frame_interface.glsl (PV_SSBO_*), shared with mesh_renderer.cpp.
layout(std430, binding = PV_SSBO_POSITIONS) readonly buffer Positions { float positions[]; };
layout(std430, binding = PV_SSBO_PAINTED) readonly buffer Painted { vec4 painted[]; };
layout(std430, binding = PV_SSBO_CLIP) writeonly buffer Clip { vec4 clip[]; };
layout(std430, binding = PV_SSBO_LIGHTING) writeonly buffer Lighting { vec4 lighting[]; };
layout(std430, binding = PV_SSBO_WEIGHTS) writeonly buffer Weights { vec4 weights[]; };
layout(std430, binding = PV_SSBO_GROUPS) writeonly buffer Groups { float groups[]; };

uniform mat4 model;         // object -> world
uniform uint vertex_count;  // vertices of the mesh

void main() {
  uint v = gl_GlobalInvocationID.x;
  if (v >= vertex_count) return;
  vec3 world = vec3(model * vec4(positions[3u * v], positions[3u * v + 1u], positions[3u * v + 2u], 1.0f));
  PvWeights paint = pv_zero_weights();
#if PV_SINGH_PAINTED
  for (int k = 0; k < 4; ++k) paint.w[k] = painted[4u * v + uint(k)];
#endif
#if PV_WIDGETS
  PvWeights w = pv_widget_weights(world);
#if PV_WIDGET_HARD
  groups[v] = pv_hard_group(world);
#endif
#else
  PvWeights w = pv_singh_weights(world, paint);
#endif
  clip[v] = pv_singh_clip_weighted(w, world);
#if PV_SINGH_BLENDED_LIGHTING
  lighting[2u * v] = pv_blend_rotation(w);
#endif
  // Always: the eye of the camera that draws the vertex, so two-sided shading turns the normal
  // towards that camera (an unwrap camera sees the far side of a surface).
  lighting[2u * v + 1u] = vec4(pv_blend_eye(w), 0.0f);
#if PV_SINGH_WEIGHTS
  for (int k = 0; k < 4; ++k) weights[4u * v + uint(k)] = w.w[k];
#endif
}
