// Mesh fragment program: two-sided Lambert lighting in linear RGB with an ambient term and a
// faint Blinn-Phong highlight; writes premultiplied color with alpha 1 (coverage comes from MSAA).
// Singh frames may also write (defines set by mesh_renderer.cpp; attachments by render_target.cpp):
//   PV_OUT_DEPTH     location 1, R32UI: the bits of the view depth along the master's axis (an
//                    integer target resolves to one sample, so edges never average depths)
//   PV_OUT_DOMINANT  location 2, R32I: the index of the largest interpolated weight
//   PV_OUT_WEIGHTS   locations 3..6, RGBA32F: the interpolated weights, four cameras each
// PV_WIDGET_HARD: fragments of triangles that span a clipping widget's cut are discarded.

// The block "Frame" (frame.camera, the lights): frame_interface.glsl.

uniform vec4 base_color;  // linear RGB; a unused

in vec3 world_position;
in vec3 shading_position;
in vec3 world_normal;
in vec3 facing_eye;
layout(location = 0) out vec4 frag_color;

#if PV_OUT_DOMINANT || PV_OUT_WEIGHTS
in vec4 singh_weights[4];
#endif
#if PV_WIDGET_HARD
centroid in vec2 clip_group;  // centroid: never extrapolated outside the triangle (MSAA edges)
#endif
#if PV_OUT_DEPTH
layout(location = 1) out uint depth_bits;
#endif
#if PV_OUT_DOMINANT
layout(location = 2) out int dominant;
#endif
#if PV_OUT_WEIGHTS
layout(location = 3) out vec4 weights0;
layout(location = 4) out vec4 weights1;
layout(location = 5) out vec4 weights2;
layout(location = 6) out vec4 weights3;
#endif

void main() {
#if PV_WIDGET_HARD
  // A triangle whose corners belong to different clipping groups spans the cut: it would be
  // stretched from the model to the cut-out, so it is not drawn. The interpolated (g, g^2) of
  // corners that differ have a variance E[g^2] - E[g]^2 > 0 everywhere inside the triangle.
  if (clip_group.y - clip_group.x * clip_group.x > 1e-4f) discard;
#endif
  vec3 n = normalize(world_normal);
  vec3 to_eye = normalize(vec3(frame.camera.eye) - shading_position);
  // Two-sided: turn the normal towards the camera that draws this point (mirroring viewports flip
  // the winding; a widget's or Singh's camera may see the side the frame's camera does not).
  // In Singh's blended lighting n and the shading position are both turned by R (mesh.vert), and
  // the eye is the master's: dot(R n, e_master - (e_master + R (p - e_b))) = dot(n, e_b - p), the
  // same test. (Testing R n against the unturned e_b - p flipped normals wherever R turns far:
  // unwrapped pieces and Singh's turned head came out nearly black.)
  if (dot(n, facing_eye - shading_position) < 0.0f) n = -n;
  vec3 color = vec3(base_color) * vec3(frame.ambient);
  for (int i = 0; i < frame.counts.x; ++i) {
    vec3 l = vec3(frame.light_direction[i]);
    float diffuse = max(dot(n, l), 0.0f);
    float specular = diffuse > 0.0f ? pow(max(dot(n, normalize(l + to_eye)), 0.0f), 48.0f) : 0.0f;
    color += vec3(frame.light_radiance[i]) * (vec3(base_color) * diffuse + 0.08f * specular);
  }
  frag_color = vec4(color, 1.0f);
#if PV_OUT_DEPTH
  depth_bits = floatBitsToUint(dot(world_position - vec3(frame.camera.eye), vec3(frame.camera.forward)));
#endif
#if PV_OUT_DOMINANT
  dominant = 0;
  float best = singh_weights[0].x;
  for (int i = 1; i < PV_SINGH_COUNT; ++i) {
    float wi = singh_weights[i / 4][i % 4];
    if (wi > best) {
      best = wi;
      dominant = i;
    }
  }
#endif
#if PV_OUT_WEIGHTS
  weights0 = singh_weights[0];
  weights1 = singh_weights[1];
  weights2 = singh_weights[2];
  weights3 = singh_weights[3];
#endif
}
