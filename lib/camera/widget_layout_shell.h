// polyview camera: eq. 4's transition shell of a laid-out widget (the fall-off region, where the
// point blend moves the model from its place to the widget's destination), sampled and measured
// against the model's box p_m: the layout's check that the shell does not smear across the model.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "camera/projection.h"
#include "camera/widget_layout.h"

namespace pv {

// A world point of the fall-off shell and its eq. 3 weight, in (0, 1).
struct ShellSample {
  glm::vec3 point{0.0f};
  float weight = 0.0f;
};

// The shell's points: the given surface points (the model's vertices) that lie in it, which are
// what eq. 4 actually moves; with no surface, a regular grid over the volume grown by its
// fall-off, about `per_axis` points along each axis. Sphere: r_in < r < r_out; box: within its
// fall-off width outside it. Empty for a hard box (clipping), a volume without fall-off or none
// (center.w = 0).
std::vector<ShellSample> shell_samples(const glsl::PvVolume& volume, const std::vector<glm::vec3>& surface = {},
                                       int per_axis = 24);

// The model's nearest canonical depth under D on a grid over p_m: what a shell sample drawn
// there is depth-tested against (eq. 4 blends z as it blends x and y).
struct SurfaceDepth {
  ScreenBox box;
  int cells = 0;               // per axis; 0: no surface given (every sample inside p_m counts)
  std::vector<float> nearest;  // cells x cells, row-major; +inf where no surface point falls
};
SurfaceDepth surface_depth(const PvCamera& D, const std::vector<glm::vec3>& surface, const ScreenBox& model,
                           int cells = 64);

// The share of the samples that eq. 4 moves off their own place (D's projection, by more than
// `moved` canonical units) and draws over the model: inside p_m, outside `own` (the volume's box
// under D) and, where a surface is given, in front of it. Each sample is drawn at
// (1 - w) D(p) + w local(p) in canonical screen space, depth included (the points blend).
// Samples drawn where they are (w near 0) are the model itself, not a smear. Samples behind
// either camera are left out; 0 when none is left.
float shell_cover(const PvCamera& D, const PvCamera& local, const std::vector<ShellSample>& samples,
                  const SurfaceDepth& depth, const ScreenBox& own, float moved);

// Each laid-out unwrap's shell_cover under the final cameras of `result`, and a warning in
// result.warnings for each above options.shell_cover_max (the layout's side choice could not avoid it).
void measure_shell_covers(LayoutResult& result, const std::vector<LayoutWidget>& widgets, const LayoutOptions& options);

}  // namespace pv
