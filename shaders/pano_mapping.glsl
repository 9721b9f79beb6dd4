// polyview shared panorama mapping, compiled both as GLSL (shaders/dewarp.frag) and as C++ with GLM
// (lib/pano/pano_mapping.h, the CPU reference of the dewarp): world direction -> panorama texture
// coordinates. Same subset rules as projection.glsl: no qualifiers, f-suffixed literals, no swizzles.
//
// The panorama frame (PRF): right-handed, z up, centered at C_P; x is the direction of pan 0, tilt 0
// (the panorama's center column on the horizon), so y points left and pan grows to the right
// (clockwise seen from above): d(pan, tilt) = (cos t cos p, -cos t sin p, sin t).
// Texture coordinates: u in [0, 1) left to right (pan -180 .. 180, u = 0.5 at pan 0), v in [0, 1]
// top to bottom (v = 0 is the image's top edge; the texture is uploaded top row first).

// map.x = projection (0 equirectangular, 1 cylindrical); map.y = tan(vfov / 2) of a cylinder.
PV_FN vec2 pv_pano_uv(vec3 d, vec4 map) {
  float horizontal = length(vec2(d.x, d.y));
  float pan = atan(-d.y, d.x);  // radians, right positive, in [-pi, pi]
  float u = pan * 0.15915494309f + 0.5f;  // 1 / (2 pi)
  float v = 0.0f;
  if (map.x < 0.5f) {
    v = 0.5f - atan(d.z, horizontal) * 0.31830988618f;  // tilt / pi
  } else {
    // A cylinder's rows are linear in height on the unit cylinder, tan(tilt) = z / horizontal.
    v = 0.5f - d.z / (2.0f * map.y * max(horizontal, 1e-30f));
  }
  return vec2(u, v);
}
