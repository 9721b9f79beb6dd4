// Mesh fragment program: two-sided Lambert lighting in linear RGB with an ambient term and a
// faint Blinn-Phong highlight; writes premultiplied color with alpha 1 (coverage comes from MSAA).

layout(std140, binding = 0) uniform Frame {
  PvCamera camera;
  vec4 light_direction[8];
  vec4 light_radiance[8];
  vec4 ambient;
  ivec4 counts;
};

uniform vec4 base_color;  // linear RGB; a unused

in vec3 world_position;
in vec3 world_normal;
out vec4 frag_color;

void main() {
  vec3 n = normalize(world_normal);
  vec3 to_eye = normalize(vec3(camera.eye) - world_position);
  // Two-sided: turn the normal towards the viewer (mirroring viewports flip the winding).
  if (dot(n, to_eye) < 0.0f) n = -n;
  vec3 color = vec3(base_color) * vec3(ambient);
  for (int i = 0; i < counts.x; ++i) {
    vec3 l = vec3(light_direction[i]);
    float diffuse = max(dot(n, l), 0.0f);
    float specular = diffuse > 0.0f ? pow(max(dot(n, normalize(l + to_eye)), 0.0f), 48.0f) : 0.0f;
    color += vec3(light_radiance[i]) * (vec3(base_color) * diffuse + 0.08f * specular);
  }
  frag_color = vec4(color, 1.0f);
}
