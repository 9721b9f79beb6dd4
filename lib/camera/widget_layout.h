// polyview camera: the automatic destination areas of the widgets paper (sections 6.2, 7.1, 10):
// where each widget's volume is shown on screen, and the pan/zoom-out of the default camera.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "camera/projection.h"
#include "camera/widget_kind.h"

namespace pv {

// How a widget's destination was chosen (names: kPlacementNames, read with enum_name()).
enum class Placement {
  Right,     // beside the model's box p_m, on its right (unwrap, or the clipping stack)
  Left,      // beside p_m, on its left
  Chained,   // right after the previous widget of its chain, continuing outward
  Child,     // beside its parent's destination (a child widget; the default camera is not moved)
  Fixed,     // the caller's destination: volume center at fixed_center, zoom * fixed_scale
  InPlace,   // fish-eye: stays where its default camera shows it
  Unplaced,  // the volume is not in front of its local camera: camera returned unchanged
};
inline constexpr const char* kPlacementNames[] = {"right", "left",     "chained", "child",
                                                  "fixed", "in_place", "unplaced"};
constexpr const auto& enum_names(Placement) { return kPlacementNames; }

// An axis-aligned box in canonical screen space (x_s, y_s; [-1, 1]^2 is the image).
struct ScreenBox {
  glm::vec2 min{0.0f};
  glm::vec2 max{0.0f};
};

// One widget as the layout sees it. Indices refer to the widgets vector (scene order).
struct LayoutWidget {
  WidgetKind kind = WidgetKind::Unwrap;
  bool automatic = true;                 // false: fixed destination (fixed_center, fixed_scale)
  glm::vec2 fixed_center{0.0f};          // canonical screen: where the volume center is put
  float fixed_scale = 1.0f;              // > 0: the local camera's zoom (lens.x) is multiplied by it
  int parent = -1;                       // parent widget (its local camera is this one's default camera); -1 = none
  int chain = -1;                        // previous widget of its chain; -1 = none (chain head or unchained)
  std::vector<glm::vec3> volume_points;  // world: points whose box bounds the source volume
                                         // (a box's 8 corners, the corners of a sphere's r_out cube);
                                         // their mean is the volume center
  PvCamera local{};                      // the local camera as built before layout, from the default camera as given
                                         // (the parent's local camera as given, for a child). Its cop is replaced,
                                         // except for Fixed/InPlace rules, which also set it.
  glsl::PvVolume volume{};               // its volume as the vertex program has it (center.w = 0: not given):
                                         // the fall-off shell that eq. 4 blends is measured from it
};

struct LayoutOptions {
  float margin = 0.02f;         // canonical units: gap to the screen edge, to p_m, between boxes
  float zoom_step = 0.9f;       // in (0, 1): the default camera's lens.x is multiplied by it per zoom step
  int max_steps = 64;           // pan and zoom steps together (alternating, pan first)
  float clip_max_width = 1.0f;  // canonical units: widest a clipping row may be (half the image)
  float shell_cover_max = 0.02f; // share of an unwrap's fall-off shell that may be drawn over the model
                                 // (in front of it, outside its volume's own box) before the report warns
  float shell_moved = 0.05f;    // canonical units: a shell sample moved less by eq. 4 is drawn in place
  bool shell_side = true;       // ties between p_m's sides go to the one whose shells cross p_m less
  std::vector<glm::vec3> model_surface;  // world: points on the meshes (their vertices, thinned): a shell
                                         // sample covers the model only where drawn in front of them;
                                         // empty: every sample inside p_m counts
};

struct WidgetDestination {
  WidgetKind kind = WidgetKind::Unwrap;
  Placement placement = Placement::Right;
  PvCamera local{};  // the local camera with its destination applied (cop; zoom for clip/fixed/fish-eye)
  ScreenBox box;     // canonical screen: the volume points projected by `local`
  bool fits = true;  // box inside the screen (margin kept) and clear of p_m and the other boxes;
                     // always true for Fixed and InPlace (not checked)
  float shell_cover = 0.0f;  // unwrap: share of its fall-off shell samples that eq. 4 draws inside p_m
                             // outside the volume's own box under the final default camera
};

struct LayoutResult {
  PvCamera default_camera{};               // the default camera after pan (cop) and zoom-out (lens.x)
  ScreenBox model_box;                     // p_m under default_camera
  std::vector<WidgetDestination> widgets;  // one per input widget, same order
  std::vector<std::string> warnings;       // e.g. "widget 2 (unwrap): no placement fits ..."
  int steps = 0;                           // pan/zoom steps applied to the default camera
};

// The destination of every widget, and the default camera panned and zoomed out until the
// automatic destinations of the top-level widgets (parent -1) are on screen and clear of the
// model's box. Deterministic and bounded (options.max_steps); a placement that does not fit ends
// in a warning naming the widget. Throws InputError for bad relations (an index out of range, a
// cycle, two widgets chained after the same one, a chain across different parents) or
// fixed_scale <= 0. model_points: world, e.g. the bounding-box corners of every mesh.
LayoutResult layout_destinations(const PvCamera& default_camera, const std::vector<glm::vec3>& model_points,
                                 const std::vector<LayoutWidget>& widgets, const LayoutOptions& options = {});

// The result as one line of JSON, for the log and the image metadata: the default camera's cop
// and zoom, steps, p_m, each widget's kind, placement, box, cop, zoom and fits, and the warnings.
std::string layout_report(const LayoutResult& result);

}  // namespace pv
