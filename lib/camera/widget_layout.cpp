#include "camera/widget_layout.h"
#include "camera/widget_layout_shell.h"
#include "camera/widget_relations.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "camera/camera.h"
#include "core/enum_names.h"
#include "core/error.h"

namespace pv {

namespace {

constexpr float kTolerance = 1e-5f;  // canonical units: float round-off allowed in the checks

// ---- Boxes in canonical screen space.

ScreenBox empty_box() {
  const float inf = std::numeric_limits<float>::infinity();
  return {glm::vec2(inf), glm::vec2(-inf)};
}
bool is_empty(const ScreenBox& b) { return b.min.x > b.max.x || b.min.y > b.max.y; }
glm::vec2 box_size(const ScreenBox& b) { return b.max - b.min; }
glm::vec2 box_center(const ScreenBox& b) { return 0.5f * (b.min + b.max); }
ScreenBox translated(const ScreenBox& b, glm::vec2 d) { return {b.min + d, b.max + d}; }
ScreenBox united(const ScreenBox& a, const ScreenBox& b) { return {glm::min(a.min, b.min), glm::max(a.max, b.max)}; }
void extend(ScreenBox& b, glm::vec2 p) { b = united(b, {p, p}); }

// True when the boxes come closer than `gap` on both axes (touching boxes, gap 0, are disjoint).
bool overlaps(const ScreenBox& a, const ScreenBox& b, float gap) {
  if (is_empty(a) || is_empty(b)) return false;
  const float g = gap - kTolerance;
  return a.min.x < b.max.x + g && b.min.x < a.max.x + g && a.min.y < b.max.y + g && b.min.y < a.max.y + g;
}
bool inside(const ScreenBox& b, const ScreenBox& area) {
  return b.min.x >= area.min.x - kTolerance && b.min.y >= area.min.y - kTolerance &&
         b.max.x <= area.max.x + kTolerance && b.max.y <= area.max.y + kTolerance;
}
// A center for an extent of half-size `half` inside [lo, hi]: c clamped, or the middle if too big.
float clamp_center(float c, float half, float lo, float hi) {
  if (hi - lo < 2.0f * half) return 0.5f * (lo + hi);
  return std::clamp(c, lo + half, hi - half);
}

// ---- Projection (the CPU twin: project_point).

struct PointsBox {
  ScreenBox box = empty_box();
  int behind = 0;  // points at or behind the camera's eye plane, left out of the box
};
PointsBox project_points_box(const PvCamera& camera, const std::vector<glm::vec3>& points) {
  PointsBox out;
  for (const glm::vec3& p : points) {
    if (glsl::pv_view_point(camera, p).z <= 0.0f) {
      ++out.behind;
      continue;
    }
    extend(out.box, glm::vec2(project_point(camera, p)));
  }
  return out;
}
glm::vec3 volume_center(const std::vector<glm::vec3>& points) {
  glm::vec3 sum(0.0f);
  for (const glm::vec3& p : points) sum += p;
  return points.empty() ? sum : sum / static_cast<float>(points.size());
}
glm::vec2 viewport_scale(const PvCamera& c) { return {c.viewport.x, c.viewport.y}; }
glm::vec2 cop_of(const PvCamera& c) { return {c.cop.x, c.cop.y}; }
void set_cop(PvCamera& c, glm::vec2 cop) { c.cop.x = cop.x, c.cop.y = cop.y; }
// x_s = sx (x + cop_x) + tx: a cop change dc moves every projected point by sx dc (same in y).
glm::vec2 cop_for_shift(const PvCamera& c, glm::vec2 screen_shift) { return screen_shift / viewport_scale(c); }
// The cop that puts world point p at screen point target (eq. 1: cop = destination center).
glm::vec2 cop_placing(PvCamera c, glm::vec3 p, glm::vec2 target) {
  set_cop(c, glm::vec2(0.0f));
  return cop_for_shift(c, target - glm::vec2(project_point(c, p)));
}

std::string widget_name(const std::vector<LayoutWidget>& widgets, int k) {
  return "widget " + std::to_string(k) + " (" + enum_name(widgets[k].kind) + ")";
}

// ---- Layout state.

// A chain's automatic members, head first; an unchained widget is a row of one.
struct Row {
  std::vector<int> members;
  int parent = -1;       // the members' parent; -1 = top level (the pan/zoom loop applies)
  int anchor = -1;       // a fixed widget the row continues after; -1 = placed by the rules
  bool clip = false;     // headed by a clipping widget: a row of the clipping stack
  bool possible = true;  // small enough to fit on screen at all
  int side = 0;          // placed: the Direction it was laid out in (kRight for a top-level tie)
  ScreenBox box;         // placed: the union of its members' boxes
};

// Invariant: once done[k], camera[k] is widget k's final local camera and box[k] its volume's box.
struct Layout {
  Layout(const std::vector<LayoutWidget>& w, const LayoutOptions& o) : widgets(w), options(o) {}
  const std::vector<LayoutWidget>& widgets;
  const LayoutOptions& options;
  ScreenBox usable;              // the screen less the margin
  std::vector<PvCamera> camera;  // per widget: local camera, cop 0 until placed (clip: fitted zoom)
  std::vector<ScreenBox> box0;   // the volume's box under camera[k] with cop 0
  std::vector<ScreenBox> box;    // placed box (for a row member: box0 shifted by the cop)
  std::vector<bool> done;        // box and camera final
  std::vector<std::vector<ShellSample>> shell;  // per widget: its fall-off shell (unwraps only)
  std::vector<Row> rows;
  LayoutResult result;
};

bool is_top_level(const Row& row) { return row.parent < 0 && row.anchor < 0; }

// The rows' extent when laid out along x (horizontal) or y: x = along (sum), y = across (max).
glm::vec2 row_extent(const Layout& L, const Row& row, bool horizontal) {
  glm::vec2 e(0.0f);
  for (int k : row.members) {
    const glm::vec2 s = box_size(L.box0[k]);
    e.x += horizontal ? s.x : s.y;
    e.y = std::max(e.y, horizontal ? s.y : s.x);
  }
  return e;
}

enum Direction { kRight = 0, kLeft = 1, kUp = 2, kDown = 3 };

// Lays the row's members one after another from `edge` in direction dir (chain order, adjacent
// boxes), centered across at `across_center`. Sets L.box of the members and returns their union.
ScreenBox lay_row(Layout& L, const Row& row, int dir, float edge, float across_center) {
  ScreenBox row_box = empty_box();
  const bool horizontal = dir == kRight || dir == kLeft;
  const float sign = (dir == kRight || dir == kUp) ? 1.0f : -1.0f;
  for (int k : row.members) {
    const glm::vec2 s = box_size(L.box0[k]);
    const float along = horizontal ? s.x : s.y;
    const float start = sign > 0.0f ? edge : edge - along;
    const glm::vec2 target_min =
        horizontal ? glm::vec2(start, across_center - 0.5f * s.y) : glm::vec2(across_center - 0.5f * s.x, start);
    L.box[k] = translated(L.box0[k], target_min - L.box0[k].min);
    row_box = united(row_box, L.box[k]);
    edge += sign * along;
  }
  return row_box;
}

// ---- Setup: local cameras with cop 0, their volume boxes, fixed destinations, rows.

void setup_cameras(Layout& L) {
  const size_t n = L.widgets.size();
  L.camera.resize(n);
  L.box0.assign(n, empty_box());
  L.box.assign(n, empty_box());
  L.done.assign(n, false);
  L.result.widgets.resize(n);
  L.shell.resize(n);
  for (size_t k = 0; k < n; ++k) {
    const LayoutWidget& w = L.widgets[k];
    if (w.kind == WidgetKind::Unwrap) L.shell[k] = shell_samples(w.volume, L.options.model_surface);
    WidgetDestination& d = L.result.widgets[k];
    d.kind = w.kind;
    d.local = w.local;
    L.camera[k] = w.local;
    set_cop(L.camera[k], glm::vec2(0.0f));
    const PointsBox pb = project_points_box(L.camera[k], w.volume_points);
    L.box0[k] = pb.box;
    if (pb.behind > 0 || w.volume_points.empty()) {
      d.placement = Placement::Unplaced;
      d.fits = false;
      L.camera[k] = w.local;
      L.box[k] = project_points_box(w.local, w.volume_points).box;
      L.done[k] = true;
      L.result.warnings.push_back(widget_name(L.widgets, static_cast<int>(k)) +
                                  ": its volume is not in front of its local camera; not laid out");
    } else if (!w.automatic) {
      // Fixed destination: zoom * fixed_scale, then the cop that puts the volume center there.
      L.camera[k].lens.x *= w.fixed_scale;
      set_cop(L.camera[k], cop_placing(L.camera[k], volume_center(w.volume_points), w.fixed_center));
      L.box[k] = project_points_box(L.camera[k], w.volume_points).box;
      d.placement = Placement::Fixed;
      L.done[k] = true;
    }
  }
}

// The widget k is the head of a row unless it follows an automatic, laid-out widget of its chain.
bool starts_row(Layout& L, int k, int& anchor) {
  const int pred = L.widgets[k].chain;
  anchor = -1;
  if (pred < 0 || L.result.widgets[pred].placement == Placement::Unplaced) return true;
  if (L.widgets[pred].kind == WidgetKind::Fisheye) {
    L.result.warnings.push_back(widget_name(L.widgets, k) + ": chained after fish-eye widget " + std::to_string(pred) +
                                ", which is not laid out; placed as a chain head");
    return true;
  }
  if (!L.widgets[pred].automatic) anchor = pred;  // continues after a fixed destination
  return anchor >= 0;
}

void build_rows(Layout& L) {
  const int n = static_cast<int>(L.widgets.size());
  std::vector<int> follower(n, -1);
  for (int k = 0; k < n; ++k)
    if (L.widgets[k].chain >= 0) follower[L.widgets[k].chain] = k;
  auto laid_out = [&](int k) {
    return k >= 0 && L.widgets[k].kind != WidgetKind::Fisheye && L.widgets[k].automatic &&
           L.result.widgets[k].placement != Placement::Unplaced;
  };
  for (int k = 0; k < n; ++k) {
    int anchor = -1;
    if (!laid_out(k) || !starts_row(L, k, anchor)) continue;
    Row row;
    row.parent = L.widgets[k].parent;
    row.anchor = anchor;
    row.clip = L.widgets[k].kind == WidgetKind::Clip;
    for (int m = k; laid_out(m); m = follower[m]) row.members.push_back(m);
    L.rows.push_back(row);
  }
}

// Section 7.1: the clipping sections' local cameras zoomed out (one factor for all) so that the
// stack fits the screen height and no row is wider than options.clip_max_width.
void fit_clip_stack(Layout& L) {
  float total_height = 0.0f, widest = 0.0f;
  int count = 0;
  for (const Row& row : L.rows) {
    if (!row.clip || !is_top_level(row)) continue;
    const glm::vec2 e = row_extent(L, row, true);
    total_height += e.y;
    widest = std::max(widest, e.x);
    ++count;
  }
  if (count == 0) return;
  const float room = box_size(L.usable).y - L.options.margin * static_cast<float>(count - 1);
  float factor = 1.0f;
  if (total_height > room) factor = room / total_height;
  if (widest * factor > L.options.clip_max_width) factor = L.options.clip_max_width / widest;
  if (!(factor < 1.0f)) return;
  for (const Row& row : L.rows) {
    if (!row.clip || !is_top_level(row)) continue;
    for (int k : row.members) {
      L.camera[k].lens.x *= factor;
      L.box0[k] = project_points_box(L.camera[k], L.widgets[k].volume_points).box;
    }
  }
}

// A top-level row that could never fit, whatever the default camera does, is left out of the loop.
void mark_impossible_rows(Layout& L) {
  const glm::vec2 usable = box_size(L.usable);
  for (Row& row : L.rows) {
    if (!is_top_level(row)) continue;
    const glm::vec2 e = row_extent(L, row, true);
    row.possible = e.x + L.options.margin <= usable.x && e.y <= usable.y;
    if (row.possible) continue;
    char size[64];
    std::snprintf(size, sizeof size, "%.3g x %.3g", e.x, e.y);
    L.result.warnings.push_back(widget_name(L.widgets, row.members[0]) + ": its volume's box (" + size +
                                " canonical units, with its chain) is larger than the screen allows "
                                "under its own camera; no pan or zoom of the default camera can fit it");
  }
}

// ---- Top level: placement beside p_m under the default camera D (sections 6.2, 7.1).

ScreenBox model_box(const PvCamera& D, const std::vector<glm::vec3>& model_points) {
  ScreenBox b = project_points_box(D, model_points).box;
  if (!is_empty(b)) return b;
  const glm::vec2 axis = viewport_scale(D) * cop_of(D) + glm::vec2(D.viewport.z, D.viewport.w);
  return {axis, axis};  // no model point in front: an empty box at the view axis
}

// Clipping rows, stacked top to bottom in widget order on `side`, the stack centered on p_m.
void place_clip_stack(Layout& L, const ScreenBox& model, int side, std::vector<ScreenBox>& occupied) {
  const float m = L.options.margin;
  float height = -m;
  for (const Row& row : L.rows)
    if (row.clip && is_top_level(row)) height += row_extent(L, row, true).y + m;
  if (height <= 0.0f) return;
  float top = clamp_center(box_center(model).y, 0.5f * height, L.usable.min.y, L.usable.max.y) + 0.5f * height;
  const float edge = side == kRight ? model.max.x + m : model.min.x - m;
  for (Row& row : L.rows) {
    if (!row.clip || !is_top_level(row)) continue;
    const float h = row_extent(L, row, true).y;
    row.box = lay_row(L, row, side, edge, top - 0.5f * h);
    row.side = side;
    occupied.push_back(row.box);
    top -= h + m;
  }
}

// The local camera that draws widget k at its laid-out box L.box[k] (the cop that moves box0 there).
PvCamera placed_camera(const Layout& L, int k) {
  PvCamera c = L.camera[k];
  set_cop(c, cop_for_shift(c, L.box[k].min - L.box0[k].min));
  return c;
}

// The largest share of a member's fall-off shell that eq. 4 draws over the model under D, the row
// laid out as it is (the warning is per widget too).
float row_shell_cover(const Layout& L, const Row& row, const PvCamera& D, const SurfaceDepth& depth) {
  float cover = 0.0f;
  for (int k : row.members)
    if (!L.shell[k].empty())
      cover = std::max(cover, shell_cover(D, placed_camera(L, k), L.shell[k], depth,
                                          project_points_box(D, L.widgets[k].volume_points).box, L.options.shell_moved));
  return cover;
}

// Of two sides that overflow the screen alike: `tie` (the roomier) unless its shells cross the
// model more than options.shell_cover_max allows and the other side's cross it less (the side
// the volume is nearer to, mostly). Figures whose band is acceptable keep their side.
int less_shell_cover(Layout& L, const Row& row, const PvCamera& D, const ScreenBox& model,
                     const std::array<float, 2>& edge, float cy, int tie) {
  bool any = false;
  for (int k : row.members) any = any || !L.shell[k].empty();
  if (!any) return tie;
  const SurfaceDepth depth = surface_depth(D, L.options.model_surface, model);
  std::array<float, 2> cover{};
  for (int side : {kRight, kLeft}) {
    lay_row(L, row, side, edge[side], cy);
    cover[side] = row_shell_cover(L, row, D, depth);
  }
  const int other = tie == kRight ? kLeft : kRight;
  return cover[tie] > L.options.shell_cover_max && cover[other] < cover[tie] - kTolerance ? other : tie;
}

// An unwrap row: vertically at D's view of its head's volume center (clamped on screen), beside
// p_m, pushed outward past boxes already on that side; the side that overflows the screen less
// wins, ties going to the side with more room.
void place_unwrap_row(Layout& L, Row& row, const PvCamera& D, const ScreenBox& model, int roomier,
                      std::array<std::vector<ScreenBox>, 2>& occupied) {
  const float m = L.options.margin;
  const glm::vec2 e = row_extent(L, row, true);
  const glm::vec3 c = volume_center(L.widgets[row.members[0]].volume_points);
  float cy = box_center(model).y;
  if (glsl::pv_view_point(D, c).z > 0.0f) cy = project_point(D, c).y;
  cy = clamp_center(cy, 0.5f * e.y, L.usable.min.y, L.usable.max.y);
  std::array<float, 2> edge{}, overflow{};
  for (int side : {kRight, kLeft}) {
    const float sign = side == kRight ? 1.0f : -1.0f;
    edge[side] = side == kRight ? model.max.x + m : model.min.x - m;
    for (size_t pass = 0; pass <= occupied[side].size(); ++pass) {
      const float lo = sign > 0.0f ? edge[side] : edge[side] - e.x;
      const ScreenBox b{{lo, cy - 0.5f * e.y}, {lo + e.x, cy + 0.5f * e.y}};
      bool moved = false;
      for (const ScreenBox& o : occupied[side]) {
        if (!overlaps(b, o, m)) continue;
        edge[side] = sign > 0.0f ? std::max(edge[side], o.max.x + m) : std::min(edge[side], o.min.x - m);
        moved = true;
      }
      if (!moved) break;
    }
    overflow[side] = sign > 0.0f ? std::max(0.0f, edge[side] + e.x - L.usable.max.x)
                                 : std::max(0.0f, L.usable.min.x - (edge[side] - e.x));
  }
  int side = roomier;
  if (overflow[kRight] < overflow[kLeft] - kTolerance) side = kRight;
  if (overflow[kLeft] < overflow[kRight] - kTolerance) side = kLeft;
  if (L.options.shell_side && std::abs(overflow[kRight] - overflow[kLeft]) <= kTolerance)
    side = less_shell_cover(L, row, D, model, edge, cy, side);
  row.box = lay_row(L, row, side, edge[side], cy);
  row.side = side;
  occupied[side].push_back(row.box);
}

// The members' placements: the head by its side (or Child), the others Chained.
void set_row_placements(Layout& L, const Row& row, Placement head) {
  for (size_t i = 0; i < row.members.size(); ++i)
    L.result.widgets[row.members[i]].placement = i == 0 ? head : Placement::Chained;
}

// Places every top-level row under D; returns p_m.
ScreenBox place_top_level(Layout& L, const PvCamera& D, const std::vector<glm::vec3>& model_points) {
  const ScreenBox model = model_box(D, model_points);
  const float room_right = L.usable.max.x - model.max.x;
  const float room_left = model.min.x - L.usable.min.x;
  const int roomier = room_right >= room_left ? kRight : kLeft;
  std::array<std::vector<ScreenBox>, 2> occupied;
  place_clip_stack(L, model, roomier, occupied[roomier]);
  for (Row& row : L.rows)
    if (!row.clip && is_top_level(row)) place_unwrap_row(L, row, D, model, roomier, occupied);
  for (const Row& row : L.rows)
    if (is_top_level(row)) set_row_placements(L, row, row.side == kRight ? Placement::Right : Placement::Left);
  return model;
}

// Each member of a top-level row: on screen (margin kept), clear of p_m and of the other rows.
bool check_top_level(Layout& L, const ScreenBox& model) {
  bool all_fit = true;
  for (size_t r = 0; r < L.rows.size(); ++r) {
    if (!is_top_level(L.rows[r])) continue;
    for (int k : L.rows[r].members) {
      bool fits = inside(L.box[k], L.usable) && !overlaps(L.box[k], model, 0.0f);
      for (size_t q = 0; q < L.rows.size() && fits; ++q)
        if (q != r && is_top_level(L.rows[q]) && overlaps(L.box[k], L.rows[q].box, 0.0f)) fits = false;
      L.result.widgets[k].fits = fits;
      if (!fits && L.rows[r].possible) all_fit = false;
    }
  }
  return all_fit;
}

// Pan: D's cop moves the model and everything placed beside it so that their union is centered
// on the screen (the model moves away from the crowded side). False when already centered.
bool pan_default(const Layout& L, PvCamera& D, const ScreenBox& model) {
  ScreenBox content = model;
  for (const Row& row : L.rows)
    if (is_top_level(row) && row.possible) content = united(content, row.box);
  const float shift = box_center(L.usable).x - box_center(content).x;
  if (std::abs(shift) < kTolerance) return false;
  set_cop(D, cop_of(D) + cop_for_shift(D, glm::vec2(shift, 0.0f)));
  return true;
}

// A placed row's local cameras get the cop that moves box0 onto the placed box; the row is done.
void commit_row(Layout& L, const Row& row) {
  for (int k : row.members) {
    set_cop(L.camera[k], cop_for_shift(L.camera[k], L.box[k].min - L.box0[k].min));
    L.done[k] = true;
  }
}

// Sections 6.2 and 7.1: place, and while a destination is off screen or on p_m, alternately pan
// and zoom out D (the local cameras keep their zoom). At most options.max_steps steps.
void fit_top_level(Layout& L, PvCamera& D, const std::vector<glm::vec3>& model_points) {
  bool pan_next = true;
  for (;;) {
    L.result.model_box = place_top_level(L, D, model_points);
    const bool all_fit = check_top_level(L, L.result.model_box);
    if (all_fit || L.result.steps >= L.options.max_steps) break;
    const bool panned = pan_next && pan_default(L, D, L.result.model_box);
    if (!panned) D.lens.x *= L.options.zoom_step;
    pan_next = !panned;
    ++L.result.steps;
  }
  for (const Row& row : L.rows) {
    if (!is_top_level(row)) continue;
    commit_row(L, row);
    for (int k : row.members)
      if (row.possible && !L.result.widgets[k].fits)
        L.result.warnings.push_back(widget_name(L.widgets, k) +
                                    ": no placement fits on screen and clear of the model after " +
                                    std::to_string(L.result.steps) + " steps");
  }
}

// ---- Dependents: fish-eyes, children and rows after a fixed destination (D is final here).

// Fish-eye: zoom scaled as its default camera's (D, or the parent's local camera) was, cop so that
// its volume center stays where the laid-out default camera shows it (eq. 2c): not laid out.
void place_fisheye(Layout& L, int k, const PvCamera& D0, const PvCamera& D1) {
  const int p = L.widgets[k].parent;
  const PvCamera& before = p < 0 ? D0 : L.widgets[p].local;
  const PvCamera& after = p < 0 ? D1 : L.camera[p];
  const glm::vec3 c = volume_center(L.widgets[k].volume_points);
  L.done[k] = true;
  if (glsl::pv_view_point(after, c).z <= 0.0f) {
    L.result.widgets[k].placement = Placement::Unplaced;
    L.result.widgets[k].fits = false;
    L.camera[k] = L.widgets[k].local;
    L.result.warnings.push_back(widget_name(L.widgets, k) + ": its center is behind its default camera");
  } else {
    L.result.widgets[k].placement = Placement::InPlace;
    L.camera[k].lens.x *= after.lens.x / before.lens.x;
    set_cop(L.camera[k], cop_placing(L.camera[k], c, glm::vec2(project_point(after, c))));
  }
  L.box[k] = project_points_box(L.camera[k], L.widgets[k].volume_points).box;
}

bool row_clear(const Layout& L, const Row& row, const std::vector<ScreenBox>& obstacles) {
  for (int k : row.members) {
    if (!inside(L.box[k], L.usable)) return false;
    for (const ScreenBox& o : obstacles)
      if (overlaps(L.box[k], o, 0.0f)) return false;
  }
  return true;
}

// Lays the row from the reference box (the parent's or the fixed predecessor's destination) in dir.
void lay_row_beside(Layout& L, const Row& row, const ScreenBox& ref, int dir, float gap) {
  const bool horizontal = dir == kRight || dir == kLeft;
  const std::array<float, 4> edge = {ref.max.x + gap, ref.min.x - gap, ref.max.y + gap, ref.min.y - gap};
  const float half = 0.5f * row_extent(L, row, horizontal).y;
  const float across = horizontal ? clamp_center(box_center(ref).y, half, L.usable.min.y, L.usable.max.y)
                                  : clamp_center(box_center(ref).x, half, L.usable.min.x, L.usable.max.x);
  lay_row(L, row, dir, edge[dir], across);
}

// A child row (section 10.2): beside its parent's destination, trying right, left, above, below in
// order of the room towards the screen edge; the first on screen and clear of p_m and every placed
// box wins, else the roomiest with a warning. A row after a fixed destination continues right
// after it (adjacent). D never moves for these.
void place_dependent_row(Layout& L, const Row& row, const std::vector<ScreenBox>& obstacles) {
  const bool anchored = row.anchor >= 0;
  const int ref_widget = anchored ? row.anchor : row.parent;
  const ScreenBox ref = L.box[ref_widget];
  const std::array<float, 4> room = {L.usable.max.x - ref.max.x, ref.min.x - L.usable.min.x, L.usable.max.y - ref.max.y,
                                     ref.min.y - L.usable.min.y};
  std::array<int, 4> order = {kRight, kLeft, kUp, kDown};
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return room[a] > room[b]; });
  if (anchored) order[0] = kRight;
  const float gap = anchored ? 0.0f : L.options.margin;
  bool fits = false;
  for (int t = 0; t < (anchored ? 1 : 4) && !fits; ++t) {
    lay_row_beside(L, row, ref, order[t], gap);
    fits = row_clear(L, row, obstacles);
  }
  if (!fits) {
    lay_row_beside(L, row, ref, order[0], gap);
    L.result.warnings.push_back(widget_name(L.widgets, row.members[0]) + ": no placement " +
                                (anchored ? "after" : "beside") + " the destination of widget " +
                                std::to_string(ref_widget) +
                                " is on screen and clear of the model and the other destinations "
                                "(the default camera is not moved for it)");
  }
  set_row_placements(L, row, anchored ? Placement::Chained : Placement::Child);
  for (int k : row.members) L.result.widgets[k].fits = fits;
  commit_row(L, row);
}

// The boxes a dependent row must keep clear of: p_m and every placed destination but fish-eyes'.
std::vector<ScreenBox> placed_boxes(const Layout& L) {
  std::vector<ScreenBox> boxes = {L.result.model_box};
  for (size_t k = 0; k < L.widgets.size(); ++k)
    if (L.done[k] && L.widgets[k].kind != WidgetKind::Fisheye && L.result.widgets[k].placement != Placement::Unplaced)
      boxes.push_back(L.box[k]);
  return boxes;
}

void mark_unplaced_row(Layout& L, const Row& row, int reference) {
  for (int k : row.members) {
    L.camera[k] = L.widgets[k].local;
    L.box[k] = project_points_box(L.camera[k], L.widgets[k].volume_points).box;
    L.result.widgets[k].placement = Placement::Unplaced;
    L.result.widgets[k].fits = false;
    L.done[k] = true;
    L.result.warnings.push_back(widget_name(L.widgets, k) + ": widget " + std::to_string(reference) +
                                " it is laid out after is not placed; not laid out");
  }
}

// Parents before children, in widget order: passes until nothing is left (relations are acyclic).
void place_dependents(Layout& L, const PvCamera& D0, const PvCamera& D1) {
  for (bool progress = true; progress;) {
    progress = false;
    for (size_t k = 0; k < L.widgets.size(); ++k) {
      const int p = L.widgets[k].parent;
      if (L.done[k] || L.widgets[k].kind != WidgetKind::Fisheye || (p >= 0 && !L.done[p])) continue;
      place_fisheye(L, static_cast<int>(k), D0, D1);
      progress = true;
    }
    for (const Row& row : L.rows) {
      const int ref = row.anchor >= 0 ? row.anchor : row.parent;
      if (is_top_level(row) || L.done[row.members[0]] || !L.done[ref]) continue;
      if (L.result.widgets[ref].placement == Placement::Unplaced)
        mark_unplaced_row(L, row, ref);
      else
        place_dependent_row(L, row, placed_boxes(L));
      progress = true;
    }
  }
}

}  // namespace

LayoutResult layout_destinations(const PvCamera& default_camera, const std::vector<glm::vec3>& model_points,
                                 const std::vector<LayoutWidget>& widgets, const LayoutOptions& options) {
  check_widget_relations(widgets);
  check_layout_options(options);
  Layout L(widgets, options);
  L.usable = {glm::vec2(-1.0f + options.margin), glm::vec2(1.0f - options.margin)};
  setup_cameras(L);
  const int behind = project_points_box(default_camera, model_points).behind;
  if (behind > 0)
    L.result.warnings.push_back("model: " + std::to_string(behind) +
                                " of its points are behind the default camera; p_m bounds the others");
  build_rows(L);
  fit_clip_stack(L);
  mark_impossible_rows(L);
  PvCamera D = default_camera;
  fit_top_level(L, D, model_points);
  place_dependents(L, default_camera, D);
  L.result.default_camera = D;
  for (size_t k = 0; k < widgets.size(); ++k) {
    L.result.widgets[k].local = L.camera[k];
    L.result.widgets[k].box = project_points_box(L.camera[k], widgets[k].volume_points).box;
  }
  measure_shell_covers(L.result, widgets, options);
  return L.result;
}

}  // namespace pv
