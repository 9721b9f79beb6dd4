// polyview shared math of the non-linear perspective widgets (the widgets paper, sections 7-10):
// each widget's source volume and fall-off (eq. 3), nested parent-child shares, and the weights
// that eq. 4 blends the default camera (camera 0 of the Singh block) and the widgets' local
// cameras (cameras 1..n-1) with. Compiled as GLSL after singh.glsl and as C++ with GLM
// (lib/camera/projection.h), like it.

// The source volume of the widget whose local camera is camera i (std140: vec4 members only).
struct PvVolume {
  vec4 center;   // xyz = center (world); w = 1 sphere, 2 box (0: none, camera 0)
  vec4 radii;    // sphere: x = r_in, y = r_out; box: z = fall-off width (0 = hard); w = 1 when hard (clipping)
  vec4 axis_x;   // box: xyz = unit axis (world), w = half extent along it
  vec4 axis_y;
  vec4 axis_z;
  ivec4 relation;  // x = the camera index of its default camera: 0 (the scene's) or its parent's
};

// The functions below read the volumes as the block "Widgets" (GLSL) or a reference parameter
// (C++), like singh.glsl's functions read "Singh". A program built for one setup declares the
// parents as a constant array (pv_widget_parent), so the nested shares stay in registers.
#ifdef __cplusplus
struct PvWidgetBlock {
  PvVolume volumes[PV_MAX_CAMERAS];
};
#define PV_WIDGETS_PARAM const PvSingh &singh, const PvWidgetBlock &widgets,
#define PV_WIDGETS_ARG singh, widgets,
#define PV_WIDGET_VOLUME(i) widgets.volumes[i]
#define PV_WIDGET_PARENT(i) widgets.volumes[i].relation.x
#else
layout(std140, binding = PV_BINDING_WIDGETS) uniform Widgets {
  PvVolume volumes[PV_MAX_CAMERAS];
};
#define PV_WIDGETS_PARAM
#define PV_WIDGETS_ARG
#define PV_WIDGET_VOLUME(i) volumes[i]
#ifdef PV_WIDGET_CONSTANTS
#define PV_WIDGET_PARENT(i) pv_widget_parent[i]
#else
#define PV_WIDGET_PARENT(i) volumes[i].relation.x
#endif
#endif

// g(x) = (x^2 - 1)^2 (eq. 3): 1 at x = 0, 0 with zero slope at x = 1.
PV_FN float pv_falloff(float x) {
  float t = x * x - 1.0f;
  return t * t;
}

// Eq. 3 for a sphere; for a box, 1 inside and g(distance outside / width) within the width
// (a hard box, the clipping widget's, is 1 inside and 0 outside).
PV_FN float pv_volume_weight(PvVolume v, vec3 q) {
  vec3 d = q - vec3(v.center);
  if (v.center.w < 1.5f) {
    float r = length(d);
    if (r <= v.radii.x) return 1.0f;
    if (r >= v.radii.y) return 0.0f;
    return pv_falloff((r - v.radii.x) / (v.radii.y - v.radii.x));
  }
  vec3 local = vec3(dot(d, vec3(v.axis_x)), dot(d, vec3(v.axis_y)), dot(d, vec3(v.axis_z)));
  vec3 half_extent = vec3(v.axis_x.w, v.axis_y.w, v.axis_z.w);
  float outside = length(max(abs(local) - half_extent, vec3(0.0f)));
  if (outside <= 0.0f) return 1.0f;
  if (v.radii.w > 0.5f || outside >= v.radii.z) return 0.0f;
  return pv_falloff(outside / v.radii.z);
}

// Weights of the default camera (0) and every widget camera at q. Each camera's share of the
// point is passed down to its children: children with raw weights w_c (eq. 3) take
// share * w_c / max(1, sum w_c) (eq. 4's normalisation when the sum exceeds 1), and the camera
// keeps share * (1 - min(1, sum w_c)). Parents come before children (relation.x < i).
PV_FN PvWeights pv_widget_weights(PV_WIDGETS_PARAM vec3 q) {
  float raw[PV_MAX_CAMERAS];
  float children[PV_MAX_CAMERAS];
  float share[PV_MAX_CAMERAS];
  for (int i = 0; i < PV_MAX_CAMERAS; ++i) {
    raw[i] = 0.0f;
    children[i] = 0.0f;
    share[i] = 0.0f;
  }
  for (int i = 1; i < PV_SINGH_COUNT; ++i) {
    raw[i] = pv_volume_weight(PV_WIDGET_VOLUME(i), q);
    children[PV_WIDGET_PARENT(i)] += raw[i];
  }
  share[0] = 1.0f;
  for (int i = 1; i < PV_SINGH_COUNT; ++i) {
    int p = PV_WIDGET_PARENT(i);
    share[i] = share[p] * raw[i] / max(1.0f, children[p]);
  }
  PvWeights w = pv_zero_weights();
  for (int i = 0; i < PV_SINGH_COUNT; ++i) w.w[i / 4][i % 4] = share[i] * (1.0f - min(1.0f, children[i]));
  return w;
}

// The hard (clipping) widget camera that draws q alone, 0 for none: triangles whose corners
// differ are cut (mesh.frag), so a clipped section is a clean cut-out, not stretched across.
PV_FN float pv_hard_group(PV_WIDGETS_PARAM vec3 q) {
  float group = 0.0f;
  for (int i = 1; i < PV_SINGH_COUNT; ++i)
    if (PV_WIDGET_VOLUME(i).radii.w > 0.5f && pv_volume_weight(PV_WIDGET_VOLUME(i), q) > 0.5f) group = float(i);
  return group;
}
