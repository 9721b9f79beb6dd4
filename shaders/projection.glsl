// polyview shared projection math, compiled both as GLSL (the vertex program) and as C++ with GLM
// (lib/camera/projection.h, the CPU twin): one source of truth, so the two cannot drift.
// Keep to the common subset: no in/out qualifiers, float literals with an f suffix, no swizzles.
// PV_FN is `inline` in C++ and empty in GLSL.

// A linear camera as the vertex program reads it (std140: vec4 members only).
struct PvCamera {
  vec4 eye;          // world position; w unused
  vec4 right;        // world unit vector r = normalize(f x up) of the look-at basis; w unused
  vec4 up;           // world unit vector u = r x f
  vec4 forward;      // world unit vector f = normalize(center - eye)
  vec4 lens;         // x = 1/tan(fov_y/2), y = aspect (width/height), z = near, w = far (world units)
  vec4 cop;          // xy = center-of-projection shift, canonical units, added after the divide
  vec4 viewport;     // Singh's V_i: sx, sy, tx, ty (x_s = sx*x + tx, y_s = sy*y + ty)
  vec4 depth_range;  // x = z0, y = z1 (z_s = z0 + (z1 - z0)*z); zw unused
};

// A world point in the camera's view space: x right, y up, z = depth along f (> 0 in front).
PV_FN vec3 pv_view_point(PvCamera c, vec3 p) {
  vec3 d = p - vec3(c.eye);
  return vec3(dot(d, vec3(c.right)), dot(d, vec3(c.up)), dot(d, vec3(c.forward)));
}

// Clip coordinates whose perspective divide is canonical screen space (x_s, y_s, 2 z_s - 1).
// cop, viewport and depth remap are affine after the divide, so they are folded in before it:
// x_s * w = sx * (x + cop_x * w) + tx * w, with w = depth, which keeps GL's near/far clipping.
PV_FN vec4 pv_clip_from_view(PvCamera c, vec3 v) {
  float n = c.lens.z;
  float f = c.lens.w;
  float w = v.z;
  float x = v.x * c.lens.x / c.lens.y;
  float y = v.y * c.lens.x;
  float zw = (f / (f - n)) * (w - n);  // canonical z = f (w - n) / ((f - n) w): 0 at near, 1 at far
  float xs = c.viewport.x * (x + c.cop.x * w) + c.viewport.z * w;
  float ys = c.viewport.y * (y + c.cop.y * w) + c.viewport.w * w;
  float zs = c.depth_range.x * w + (c.depth_range.y - c.depth_range.x) * zw;
  return vec4(xs, ys, 2.0f * zs - w, w);
}

PV_FN vec4 pv_clip_from_world(PvCamera c, vec3 p) {
  return pv_clip_from_view(c, pv_view_point(c, p));
}

// Canonical screen space from clip coordinates: x_s, y_s in [-1, 1] on the image, z_s in [0, 1].
PV_FN vec3 pv_screen_from_clip(vec4 clip) {
  return vec3(clip.x / clip.w, clip.y / clip.w, 0.5f * (clip.z / clip.w) + 0.5f);
}

// View depth (distance along f) from a screen depth z_s: the inverse of the depth mapping above.
PV_FN float pv_view_depth_from_screen(PvCamera c, float zs) {
  float n = c.lens.z;
  float f = c.lens.w;
  float z = (zs - c.depth_range.x) / (c.depth_range.y - c.depth_range.x);
  return n * f / (f - z * (f - n));
}
