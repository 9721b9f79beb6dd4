// polyview shared math of Singh's non-linear perspective ("A Fresh Perspective", GI 2002):
// per-point camera weights from influences, and the blended camera or blended points.
// Compiled as GLSL after projection.glsl and as C++ with GLM (lib/camera/projection.h), like it.

#define PV_MAX_CAMERAS 16

// The influences of one exploratory camera (std140: vec4 members only). Intensities >= 0,
// radii > 0, decays > 0; an influence with w = 0 is off.
struct PvInfluence {
  vec4 center;       // xyz = the camera's center of interest (world); w = base weight
  vec4 positional;   // x = intensity I, y = radius R (world units), z = decay k, w = 1 when on
  vec4 directional;  // x = intensity I, y = radius R (1 = the frustum's edge), z = decay k, w = 1 when on
  vec4 painted;      // x = intensity I (times the vertex's painted value), w = 1 when on
};

// Sixteen weights, four per vec4 (arrays of scalars would be padded to vec4s in std140).
struct PvWeights {
  vec4 w[4];
};

PV_FN float pv_weight_at(PvWeights weights, int i) { return weights.w[i / 4][i % 4]; }

// All sixteen weights zero (no painted values).
PV_FN PvWeights pv_zero_weights() {
  PvWeights z;
  for (int i = 0; i < 4; ++i) z.w[i] = vec4(0.0f);
  return z;
}

// The uniform data of a Singh setup, as the vertex program's block "Singh" holds it.
struct PvSingh {
  PvCamera cameras[PV_MAX_CAMERAS];
  PvInfluence influences[PV_MAX_CAMERAS];
  vec4 rotations[PV_MAX_CAMERAS];  // camera_rotation() of each camera
  ivec4 setup;                     // x = camera count (0: the linear camera alone), y = master, z = 0 camera | 1 points blend
  vec4 viewer_rotation;            // the frame camera's camera_rotation(): the master's, the default camera's
                                   // (widgets), the average camera's (keyframe panorama); blended lighting's viewer
};

// The functions below read the setup as `singh`: in GLSL the uniform block's instance (indexing a
// uniform array is cheap, while copying 16-camera arrays into function parameters made Mesa take
// 16 s to compile the program and 3x longer per vertex); in C++ a reference parameter.
#ifdef __cplusplus
#define PV_SINGH_PARAM const PvSingh &singh,
#define PV_SINGH_ARG singh,
#else
#define PV_SINGH_PARAM
#define PV_SINGH_ARG
layout(std140, binding = PV_BINDING_SINGH) uniform Singh {
  PvSingh singh;
};
#endif

// The camera count and blend mode, read from the block; a vertex program built for one setup
// defines them as literals, so Mesa unrolls the camera loops and keeps the weights in registers
// (indexing them by a run-time count made llvmpipe's vertex stage several times slower).
#ifndef PV_SINGH_COUNT
#define PV_SINGH_COUNT singh.setup.x
#endif
#ifndef PV_SINGH_BLEND
#define PV_SINGH_BLEND singh.setup.z
#endif

// Drop-off (1 - clamp(d / R, 0, 1))^k: 1 at the center, 0 from the radius on.
PV_FN float pv_dropoff(float d, float radius, float decay) {
  float t = 1.0f - clamp(d / radius, 0.0f, 1.0f);
  return t > 0.0f ? pow(t, decay) : 0.0f;
}

// Directional coordinate u of a view-space point: 0 on the axis, 1 on the frustum's edge, with
// prismatic iso-lines: max(|x| / (depth tan(fov_x / 2)), |y| / (depth tan(fov_y / 2))).
PV_FN float pv_directional_u(PvCamera c, vec3 v) {
  return max(abs(v.x) * c.lens.x / (c.lens.y * v.z), abs(v.y) * c.lens.x / v.z);
}

// Raw weight r_i = base + positional + directional + painted (DESIGN.md, "Singh blend"), with
// which influences are on (positional, directional, painted) and the two decays given apart.
PV_FN float pv_raw_weight_with(PvCamera c, PvInfluence f, vec3 p, float painted_value, bvec3 on, vec2 decays) {
  float r = f.center.w;
  if (on.x) r += f.positional.x * pv_dropoff(length(p - vec3(f.center)), f.positional.y, decays.x);
  vec3 v = pv_view_point(c, p);
  if (on.y && v.z > 0.0f) r += f.directional.x * pv_dropoff(pv_directional_u(c, v), f.directional.y, decays.y);
  if (on.z) r += f.painted.x * painted_value;
  return r;
}

// The switches and decays as the influence holds them.
PV_FN float pv_raw_weight(PvCamera c, PvInfluence f, vec3 p, float painted_value) {
  bvec3 on = bvec3(f.positional.w > 0.5f, f.directional.w > 0.5f, f.painted.w > 0.5f);
  return pv_raw_weight_with(c, f, p, painted_value, on, vec2(f.positional.z, f.directional.z));
}

// Camera i's influence switches and decays: read from the block, or, in a program built for one
// setup, from constant arrays its defines declare (pv_singh_on, pv_singh_decays), so that
// pow(t, 2.0) compiles to t * t and switched-off influences vanish: pow with a run-time
// exponent was most of llvmpipe's per-vertex cost (docs/BENCHMARKS.md).
#ifndef PV_SINGH_CONSTANTS
#define PV_SINGH_ON(i) bvec3(singh.influences[i].positional.w > 0.5f, singh.influences[i].directional.w > 0.5f, singh.influences[i].painted.w > 0.5f)
#define PV_SINGH_DECAYS(i) vec2(singh.influences[i].positional.z, singh.influences[i].directional.z)
#else
#define PV_SINGH_ON(i) pv_singh_on[i]
#define PV_SINGH_DECAYS(i) pv_singh_decays[i]
#endif

// Normalised weights w_i = r_i / sum r; the master alone when the sum is below 1e-6.
PV_FN PvWeights pv_normalize_weights(PvWeights raw, int n, int master) {
  float sum = 0.0f;
  for (int i = 0; i < n; ++i) sum += pv_weight_at(raw, i);
  PvWeights w;
  for (int i = 0; i < 4; ++i) w.w[i] = vec4(0.0f);
  bool fallback = sum < 1e-6f;  // the master alone
  for (int i = 0; i < n; ++i) w.w[i / 4][i % 4] = fallback ? (i == master ? 1.0f : 0.0f) : pv_weight_at(raw, i) / sum;
  return w;
}

// Rotates v by the unit quaternion q = (x, y, z, w).
PV_FN vec3 pv_rotate(vec4 q, vec3 v) {
  vec3 u = vec3(q.x, q.y, q.z);
  return v + 2.0f * cross(u, cross(u, v) + q.w * v);
}

// The blended rotation of the `camera` blend: the weighted quaternion average of Markley et al.
// ("Averaging Quaternions", 2007), the unit eigenvector of the largest eigenvalue of
// M = sum w_i q_i q_i^T. M does not change when any q_i is negated, and its principal eigenvector
// is continuous in the weights wherever the two largest eigenvalues differ; for nearby rotations
// it is normalize(sum w_i s_i q_i) with short-way signs s_i, to second order in their spread.
// (Aligning signs per vertex to one camera made the blend jump where that camera changed.)
// Found by repeated squaring: M^(2^s) is, to a relative (lambda_2 / lambda_1)^(2^s), lambda_1^(2^s)
// v v^T, so its column of largest diagonal is v (up to sign, which a rotation does not see).
// PV_ROTATION_SQUARINGS = s, measured in tests/unit/test_singh_rotation.cpp (docs/CONVENTIONS.md).
#ifndef PV_ROTATION_SQUARINGS
#define PV_ROTATION_SQUARINGS 7
#endif

// M = sum w_i q_i q_i^T.
PV_FN mat4 pv_rotation_moment(PV_SINGH_PARAM PvWeights w) {
  mat4 m = mat4(0.0f);
  for (int i = 0; i < PV_SINGH_COUNT; ++i)
    m += pv_weight_at(w, i) * outerProduct(singh.rotations[i], singh.rotations[i]);
  return m;
}

// M M / trace(M M) for a symmetric M: entry (i, j) is column i . column j (10 dot products, and
// exactly symmetric again); dividing by the trace keeps the powers of M in float's range.
PV_FN mat4 pv_square_symmetric(mat4 m) {
  float a00 = dot(m[0], m[0]), a11 = dot(m[1], m[1]), a22 = dot(m[2], m[2]), a33 = dot(m[3], m[3]);
  float a01 = dot(m[0], m[1]), a02 = dot(m[0], m[2]), a03 = dot(m[0], m[3]);
  float a12 = dot(m[1], m[2]), a13 = dot(m[1], m[3]), a23 = dot(m[2], m[3]);
  float s = 1.0f / (((a00 + a11) + a22) + a33);
  return mat4(s * vec4(a00, a01, a02, a03), s * vec4(a01, a11, a12, a13), s * vec4(a02, a12, a22, a23),
              s * vec4(a03, a13, a23, a33));
}

// The principal eigenvector of a symmetric positive semi-definite M (not 0), after `squarings`
// squarings: the column of largest diagonal entry (the first of equals) of M^(2^squarings), normalised.
PV_FN vec4 pv_principal_quaternion(mat4 m, int squarings) {
  for (int k = 0; k < squarings; ++k) m = pv_square_symmetric(m);
  int j = 0;
  for (int i = 1; i < 4; ++i)
    if (m[i][i] > m[j][j]) j = i;
  return normalize(m[j]);
}

PV_FN vec4 pv_blend_rotation(PV_SINGH_PARAM PvWeights w) {
  return pv_principal_quaternion(pv_rotation_moment(PV_SINGH_ARG w), PV_ROTATION_SQUARINGS);
}

// Singh's interpolated camera: eye and zoom, near, far, cop, viewport and depth range averaged
// with the weights, the rotation by quaternion (pv_blend_rotation). The aspect is the image's,
// the same for every camera.
PV_FN PvCamera pv_blend_cameras(PV_SINGH_PARAM PvWeights w) {
  PvCamera b;
  b.eye = vec4(0.0f);
  b.lens = vec4(0.0f);
  b.cop = vec4(0.0f);
  b.viewport = vec4(0.0f);
  b.depth_range = vec4(0.0f);
  for (int i = 0; i < PV_SINGH_COUNT; ++i) {
    float wi = pv_weight_at(w, i);
    b.eye += wi * singh.cameras[i].eye;
    b.lens += wi * singh.cameras[i].lens;
    b.cop += wi * singh.cameras[i].cop;
    b.viewport += wi * singh.cameras[i].viewport;
    b.depth_range += wi * singh.cameras[i].depth_range;
  }
  b.lens.y = singh.cameras[singh.setup.y].lens.y;
  vec4 q = pv_blend_rotation(PV_SINGH_ARG w);
  b.right = vec4(pv_rotate(q, vec3(1.0f, 0.0f, 0.0f)), 0.0f);
  b.up = vec4(pv_rotate(q, vec3(0.0f, 1.0f, 0.0f)), 0.0f);
  b.forward = vec4(pv_rotate(q, vec3(0.0f, 0.0f, -1.0f)), 0.0f);
  return b;
}

// The blended eye, sum w_i eye_i (the `camera` blend's eye; used for lighting in both modes).
PV_FN vec3 pv_blend_eye(PV_SINGH_PARAM PvWeights w) {
  vec3 e = vec3(0.0f);
  for (int i = 0; i < PV_SINGH_COUNT; ++i) e += pv_weight_at(w, i) * vec3(singh.cameras[i].eye);
  return e;
}

// Singh's `blended` lighting: a world vector as the vertex's blended camera (rotation q_blend)
// sees it, put where the frame's camera (the viewer the lights and the headlight belong to) would
// see it the same way: q_viewer * conj(q_blend) * v.
PV_FN vec3 pv_blended_lighting_vector(PV_SINGH_PARAM vec4 q_blend, vec3 v) {
  vec4 conj = vec4(-q_blend.x, -q_blend.y, -q_blend.z, q_blend.w);
  return pv_rotate(singh.viewer_rotation, pv_rotate(conj, v));
}

// The `points` blend (the widgets paper's cheaper form): every camera projects the point, and the
// canonical screen positions are averaged with the weights.
PV_FN vec3 pv_blend_points(PV_SINGH_PARAM PvWeights w, vec3 p) {
  vec3 q = vec3(0.0f);
  for (int i = 0; i < PV_SINGH_COUNT; ++i)
    q += pv_weight_at(w, i) * pv_screen_from_clip(pv_clip_from_world(singh.cameras[i], p));
  return q;
}

// Normalised weights of every camera at a world point whose painted value for camera i is
// painted.w[i / 4][i % 4] (zero where nothing is painted).
PV_FN PvWeights pv_singh_weights(PV_SINGH_PARAM vec3 p, PvWeights painted) {
  PvWeights raw;
  for (int i = 0; i < 4; ++i) raw.w[i] = vec4(0.0f);
  for (int i = 0; i < PV_SINGH_COUNT; ++i)
    raw.w[i / 4][i % 4] = pv_raw_weight_with(singh.cameras[i], singh.influences[i], p, pv_weight_at(painted, i),
                                             PV_SINGH_ON(i), PV_SINGH_DECAYS(i));
  return pv_normalize_weights(raw, PV_SINGH_COUNT, singh.setup.y);
}

// Clip coordinates of a world point under the Singh setup. The camera blend keeps the blended
// camera's depth as w (GL clipping and perspective-correct interpolation still apply); the
// point blend is already in screen space (w = 1).
PV_FN vec4 pv_singh_clip_weighted(PV_SINGH_PARAM PvWeights w, vec3 p) {
  if (PV_SINGH_BLEND == 0) return pv_clip_from_world(pv_blend_cameras(PV_SINGH_ARG w), p);
  vec3 q = pv_blend_points(PV_SINGH_ARG w, p);
  return vec4(q.x, q.y, 2.0f * q.z - 1.0f, 1.0f);
}

PV_FN vec4 pv_singh_clip(PV_SINGH_PARAM vec3 p, PvWeights painted) {
  return pv_singh_clip_weighted(PV_SINGH_ARG pv_singh_weights(PV_SINGH_ARG p, painted), p);
}
