// Mesh vertex program: projects every vertex with the frame's camera (projection.glsl) or Singh's
// blend of cameras (singh.glsl), and passes
// world-space position and normal to the fragment stage for lighting.

layout(std140, binding = 0) uniform Frame {
  PvCamera camera;           // the linear camera of this frame
  vec4 light_direction[8];   // world unit vectors towards each light; w unused
  vec4 light_radiance[8];    // linear RGB color * intensity; w unused
  vec4 ambient;              // linear RGB ambient term
  ivec4 counts;              // x = number of lights in use
};


layout(location = 0) in vec3 position;  // object space
layout(location = 1) in vec3 normal;    // object space

uniform mat4 model;          // object -> world
uniform mat3 normal_matrix;  // inverse transpose of model's upper 3x3

out vec3 world_position;
out vec3 world_normal;

void main() {
  vec4 p = model * vec4(position, 1.0f);
  world_position = vec3(p);
  world_normal = normal_matrix * normal;
#if PV_SINGH  // Singh's cameras (the block "Singh" of singh.glsl); a separate program, see mesh_renderer.cpp
  gl_Position = pv_singh_clip(world_position, pv_zero_weights());
#else
  gl_Position = pv_clip_from_world(camera, world_position);
#endif
}
