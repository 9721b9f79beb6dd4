// Mesh vertex program: projects every vertex with the frame's camera (projection.glsl) or Singh's
// blend of cameras (singh.glsl), and passes world-space position and normal to the fragment stage
// for lighting. Singh programs are built per setup (mesh_renderer.cpp) with these defines:
//   PV_SINGH            1 = Singh's cameras (the block "Singh"), 0 = the linear camera
//   PV_SINGH_PAINTED    1 = read the painted values (attributes 2..5)
//   PV_SINGH_BLENDED_LIGHTING  1 = Singh's lighting: normals as each vertex's blended camera sees them
//   PV_SINGH_WEIGHTS    1 = pass the weights on (the fragment stage writes them or the dominant camera)

layout(std140, binding = 0) uniform Frame {
  PvCamera camera;           // the linear camera of this frame (Singh: the master)
  vec4 light_direction[8];   // world unit vectors towards each light; w unused
  vec4 light_radiance[8];    // linear RGB color * intensity; w unused
  vec4 ambient;              // linear RGB ambient term
  ivec4 counts;              // x = number of lights in use
};

layout(location = 0) in vec3 position;  // object space
layout(location = 1) in vec3 normal;    // object space

uniform mat4 model;          // object -> world
uniform mat3 normal_matrix;  // inverse transpose of model's upper 3x3

out vec3 world_position;  // world, the surface point (depth outputs)
out vec3 shading_position;  // world, where lighting takes the view direction from
out vec3 world_normal;

#if PV_SINGH
#if PV_SINGH_PAINTED
layout(location = 2) in vec4 painted0;  // painted values of cameras 0..3 (unit-less, times the intensity)
layout(location = 3) in vec4 painted1;  // cameras 4..7
layout(location = 4) in vec4 painted2;  // cameras 8..11
layout(location = 5) in vec4 painted3;  // cameras 12..15
#endif
#if PV_SINGH_WEIGHTS
out vec4 singh_weights[4];  // w_0..w_15, four per vec4
#endif
#endif

void main() {
  vec4 p = model * vec4(position, 1.0f);
  world_position = vec3(p);
  shading_position = world_position;
  world_normal = normal_matrix * normal;
#if PV_SINGH  // a separate program, see mesh_renderer.cpp
  PvWeights painted = pv_zero_weights();
#if PV_SINGH_PAINTED
  painted.w[0] = painted0;
  painted.w[1] = painted1;
  painted.w[2] = painted2;
  painted.w[3] = painted3;
#endif
  PvWeights w = pv_singh_weights(world_position, painted);
  gl_Position = pv_singh_clip_weighted(w, world_position);
#if PV_SINGH_BLENDED_LIGHTING
  // The vertex's frame as its blended camera sees it, moved to where the master sees it that way.
  vec4 q = pv_blend_rotation(w);
  world_normal = pv_blended_lighting_vector(q, world_normal);
  shading_position = vec3(camera.eye) + pv_blended_lighting_vector(q, world_position - pv_blend_eye(w));
#endif
#if PV_SINGH_WEIGHTS
  for (int i = 0; i < 4; ++i) singh_weights[i] = w.w[i];
#endif
#else
  gl_Position = pv_clip_from_world(camera, world_position);
#endif
}
