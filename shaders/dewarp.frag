// Dewarp fragment program: each pixel of a pinhole view from the panorama center looks up the
// panorama along its ray (pano_mapping.glsl is prepended by lib/pano/dewarp_gpu.cpp). The texture
// is mipmapped; its u wraps (pan) and its v clamps (tilt).
//
// Filtering: anisotropic, done here as up to PV_MAX_PROBES (defined by dewarp_gpu.cpp) trilinear probes along the major axis
// of the pixel's footprint in the texture, each at the level of the footprint's width (the
// GL_EXT_texture_filter_anisotropic recipe). Not the driver's: Mesa 22.3's llvmpipe, given
// explicit gradients, samples up to hundreds of texels away from the footprint (measured on a
// ramp; docs/PANORAMAS.md). Where the view magnifies the panorama it is one bilinear lookup.

uniform sampler2D panorama;   // unit 0: linear premultiplied RGBA
uniform mat3 pixel_to_world;  // (x, y, 1) in view pixels -> world (PRF) ray; pixel (0, 0) is the
                              // center of the top-left pixel, y down (OpenCV's convention)
uniform vec4 pano_map;        // pv_pano_uv's map: projection, tan(vfov / 2)
uniform vec2 view_size;       // width, height in pixels

layout(location = 0) out vec4 frag_color;

void main() {
  // gl_FragCoord is at pixel centers, y up from the bottom row; the readback flips rows.
  vec2 pixel = vec2(gl_FragCoord.x - 0.5, view_size.y - gl_FragCoord.y - 0.5);
  vec2 uv = pv_pano_uv(pixel_to_world * vec3(pixel, 1.0), pano_map);
  // Derivatives on unwrapped u: at the seam (pan +-180) u jumps by 1 inside a 2x2 quad, which
  // would pick the coarsest mip level and draw a line; the jump is taken out before filtering.
  // Computed before any branch (derivatives need the whole quad).
  vec2 uv_dx = dFdx(uv);
  vec2 uv_dy = dFdy(uv);
  uv_dx.x -= round(uv_dx.x);
  uv_dy.x -= round(uv_dy.x);
  if (uv.y < 0.0 || uv.y > 1.0) {
    frag_color = vec4(0.0);  // above or below a cylinder's height: transparent
    return;
  }
  vec2 texels = vec2(textureSize(panorama, 0));
  float length_x = length(uv_dx * texels);  // the footprint's axes, in base-level texels
  float length_y = length(uv_dy * texels);
  float major = max(length_x, length_y);
  float minor = max(min(length_x, length_y), 1e-6);
  if (major <= 1.0) {
    frag_color = textureLod(panorama, uv, 0.0);  // magnified: bilinear
    return;
  }
  int probes = int(min(ceil(major / minor), float(PV_MAX_PROBES)));
  vec2 axis = length_x >= length_y ? uv_dx : uv_dy;
  float lod = log2(major / float(probes));
  vec4 sum = vec4(0.0);
  for (int i = 0; i < probes; ++i)
    sum += textureLod(panorama, uv + axis * ((float(i) + 0.5) / float(probes) - 0.5), lod);
  frag_color = sum / float(probes);
}
