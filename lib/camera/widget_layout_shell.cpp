#include "camera/widget_layout_shell.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "camera/camera.h"
#include "core/enum_names.h"

namespace pv {

namespace {

bool in_box(const ScreenBox& b, glm::vec2 p) {
  return p.x >= b.min.x && p.x <= b.max.x && p.y >= b.min.y && p.y <= b.max.y;
}

// The grid cell of screen point p, -1 outside the grid's box.
int cell_of(const SurfaceDepth& d, glm::vec2 p) {
  if (!in_box(d.box, p)) return -1;
  const glm::vec2 size = glm::max(d.box.max - d.box.min, glm::vec2(1e-12f));
  const glm::ivec2 c = glm::clamp(glm::ivec2((p - d.box.min) / size * static_cast<float>(d.cells)), 0, d.cells - 1);
  return c.y * d.cells + c.x;
}

ScreenBox points_box(const PvCamera& D, const std::vector<glm::vec3>& points) {
  ScreenBox b{glm::vec2(1e30f), glm::vec2(-1e30f)};
  for (const glm::vec3& p : points) {
    if (glsl::pv_view_point(D, p).z <= 0.0f) continue;
    const glm::vec2 s(project_point(D, p));
    b.min = glm::min(b.min, s), b.max = glm::max(b.max, s);
  }
  return b;
}

}  // namespace

std::vector<ShellSample> shell_samples(const glsl::PvVolume& volume, const std::vector<glm::vec3>& surface,
                                       int per_axis) {
  std::vector<ShellSample> out;
  const bool sphere = volume.center.w > 0.5f && volume.center.w < 1.5f;
  const bool box = volume.center.w > 1.5f;
  if (!(sphere || box) || per_axis < 2) return out;
  if (box && (volume.radii.w > 0.5f || !(volume.radii.z > 0.0f))) return out;  // hard or no fall-off
  if (!surface.empty()) {
    for (const glm::vec3& p : surface) {
      const float w = glsl::pv_volume_weight(volume, p);
      if (w > 0.0f && w < 1.0f) out.push_back({p, w});
    }
    return out;
  }
  // The grown volume's half extents along its axes (world axes for a sphere).
  glm::mat3 axes(1.0f);
  glm::vec3 half(volume.radii.y);
  if (box) {
    axes = glm::mat3(glm::vec3(volume.axis_x), glm::vec3(volume.axis_y), glm::vec3(volume.axis_z));
    half = glm::vec3(volume.axis_x.w, volume.axis_y.w, volume.axis_z.w) + glm::vec3(volume.radii.z);
  }
  const glm::vec3 center(volume.center);
  const float step = 2.0f / static_cast<float>(per_axis - 1);
  for (int i = 0; i < per_axis; ++i)
    for (int j = 0; j < per_axis; ++j)
      for (int k = 0; k < per_axis; ++k) {
        const glm::vec3 s = glm::vec3(i, j, k) * step - glm::vec3(1.0f);
        const glm::vec3 p = center + axes * (s * half);
        const float w = glsl::pv_volume_weight(volume, p);
        if (w > 0.0f && w < 1.0f) out.push_back({p, w});
      }
  return out;
}

SurfaceDepth surface_depth(const PvCamera& D, const std::vector<glm::vec3>& surface, const ScreenBox& model,
                           int cells) {
  SurfaceDepth d;
  d.box = model;
  if (surface.empty() || cells < 1) return d;
  d.cells = cells;
  d.nearest.assign(static_cast<size_t>(cells) * static_cast<size_t>(cells), std::numeric_limits<float>::infinity());
  for (const glm::vec3& p : surface) {
    if (glsl::pv_view_point(D, p).z <= 0.0f) continue;
    const glm::vec3 s = project_point(D, p);
    const int cell = cell_of(d, glm::vec2(s));
    if (cell >= 0) d.nearest[static_cast<size_t>(cell)] = std::min(d.nearest[static_cast<size_t>(cell)], s.z);
  }
  return d;
}

float shell_cover(const PvCamera& D, const PvCamera& local, const std::vector<ShellSample>& samples,
                  const SurfaceDepth& depth, const ScreenBox& own, float moved) {
  int seen = 0, covering = 0;
  for (const ShellSample& s : samples) {
    if (glsl::pv_view_point(D, s.point).z <= 0.0f || glsl::pv_view_point(local, s.point).z <= 0.0f) continue;
    const glm::vec3 home = project_point(D, s.point);
    const glm::vec3 at = (1.0f - s.weight) * home + s.weight * project_point(local, s.point);
    ++seen;
    if (glm::length(glm::vec2(at - home)) <= moved || !in_box(depth.box, glm::vec2(at)) || in_box(own, glm::vec2(at)))
      continue;
    const int cell = depth.cells > 0 ? cell_of(depth, glm::vec2(at)) : -1;
    const float surface = cell >= 0 ? depth.nearest[static_cast<size_t>(cell)] : 0.0f;
    if (depth.cells == 0 || (std::isfinite(surface) && at.z < surface)) ++covering;  // over the model, in front
  }
  return seen == 0 ? 0.0f : static_cast<float>(covering) / static_cast<float>(seen);
}

void measure_shell_covers(LayoutResult& result, const std::vector<LayoutWidget>& widgets, const LayoutOptions& options) {
  const PvCamera& D = result.default_camera;
  const SurfaceDepth depth = surface_depth(D, options.model_surface, result.model_box);
  for (size_t k = 0; k < widgets.size(); ++k) {
    WidgetDestination& d = result.widgets[k];
    if (widgets[k].kind != WidgetKind::Unwrap || d.placement == Placement::Unplaced) continue;
    const std::vector<ShellSample> samples = shell_samples(widgets[k].volume, options.model_surface);
    if (samples.empty()) continue;
    d.shell_cover = shell_cover(D, d.local, samples, depth, points_box(D, widgets[k].volume_points), options.shell_moved);
    if (d.shell_cover <= options.shell_cover_max) continue;
    char text[160];
    std::snprintf(text, sizeof text, "widget %zu (%s): %.0f%% of its fall-off shell (over %.0f%%)", k,
                  enum_name(widgets[k].kind), 100.0f * d.shell_cover, 100.0f * options.shell_cover_max);
    result.warnings.push_back(std::string(text) +
                              " is drawn across the model's box p_m on its way to the destination (eq. 4); "
                              "no side of p_m keeps it clear");
  }
}

}  // namespace pv
