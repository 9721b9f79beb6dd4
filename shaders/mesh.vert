// Mesh vertex program: projects every vertex with the frame's camera (projection.glsl), or takes
// the clip position Singh's compute pass gave it (singh_vertices.comp), and passes world-space
// position and normal to the fragment stage for lighting. Programs are built per setup
// (mesh_renderer.cpp) with these defines:
//   PV_SINGH            1 = Singh's cameras (the block "Singh"), 0 = the linear camera
//   PV_SINGH_BLENDED_LIGHTING  1 = Singh's lighting: normals as each vertex's blended camera sees them
//   PV_SINGH_WEIGHTS    1 = pass the weights on (the fragment stage writes them or the dominant camera)
//   PV_WIDGET_HARD      1 = pass each vertex's clipping group on (mesh.frag cuts mixed triangles)

// The block "Frame" (frame.camera, the lights) and the attribute locations: frame_interface.glsl.

layout(location = PV_ATTRIB_POSITION) in vec3 position;  // object space
layout(location = PV_ATTRIB_NORMAL) in vec3 normal;      // object space

uniform mat4 model;          // object -> world
uniform mat3 normal_matrix;  // inverse transpose of model's upper 3x3

out vec3 world_position;  // world, the surface point (depth outputs)
out vec3 shading_position;  // world, where lighting takes the view direction from
out vec3 world_normal;
out vec3 facing_eye;        // the eye two-sided shading turns the normal towards (the frame of shading_position)

#if PV_SINGH  // attributes written by the compute pass
layout(location = PV_ATTRIB_SINGH_CLIP) in vec4 singh_clip;  // clip coordinates of Singh's blend
#if PV_SINGH_BLENDED_LIGHTING
layout(location = PV_ATTRIB_BLEND_ROTATION) in vec4 blend_rotation;  // the vertex's blended rotation (quaternion)
#endif
layout(location = PV_ATTRIB_BLEND_EYE) in vec4 blend_eye;  // xyz = its blended eye (world)
#if PV_WIDGET_HARD
layout(location = PV_ATTRIB_HARD_GROUP) in float hard_group;  // the clipping camera that draws the vertex (0 = none)
centroid out vec2 clip_group;  // (g, g^2): interpolated, their variance is 0 only where all corners agree
#endif
#if PV_SINGH_WEIGHTS
layout(location = PV_ATTRIB_WEIGHTS + 0) in vec4 weights0;  // w_0..w_3
layout(location = PV_ATTRIB_WEIGHTS + 1) in vec4 weights1;  // w_4..w_7
layout(location = PV_ATTRIB_WEIGHTS + 2) in vec4 weights2;  // w_8..w_11
layout(location = PV_ATTRIB_WEIGHTS + 3) in vec4 weights3;  // w_12..w_15
out vec4 singh_weights[4];
#endif
#endif

void main() {
  vec4 p = model * vec4(position, 1.0f);
  world_position = vec3(p);
  shading_position = world_position;
  world_normal = normal_matrix * normal;
  facing_eye = vec3(frame.camera.eye);
#if PV_SINGH
  gl_Position = singh_clip;
  facing_eye = vec3(blend_eye);
#if PV_WIDGET_HARD
  clip_group = vec2(hard_group, hard_group * hard_group);
#endif
#if PV_SINGH_BLENDED_LIGHTING
  // The vertex's frame as its blended camera sees it, moved to where the master sees it that way.
  world_normal = pv_blended_lighting_vector(blend_rotation, world_normal);
  shading_position = vec3(frame.camera.eye) + pv_blended_lighting_vector(blend_rotation, world_position - vec3(blend_eye));
  facing_eye = vec3(frame.camera.eye);  // the blended eye, turned the same way (mesh.frag)
#endif
#if PV_SINGH_WEIGHTS
  singh_weights[0] = weights0;
  singh_weights[1] = weights1;
  singh_weights[2] = weights2;
  singh_weights[3] = weights3;
#endif
#else
  gl_Position = pv_clip_from_world(frame.camera, world_position);
#endif
}
