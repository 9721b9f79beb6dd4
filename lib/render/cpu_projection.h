// polyview render: the CPU twin of the vertex program for many points at once — the linear camera,
// Singh's blend (shaders/singh.glsl; keyframe panoramas through its painted values) or the widgets'
// (shaders/widgets.glsl), batched by blocks of points, threaded over chunks. The batch form is a
// hand-vectorised copy of the shared GLSL (each copied formula names its original in
// cpu_projection.cpp); tests/unit/test_cpu_projection.cpp holds it to the shared-source twin.
#pragma once

#include <span>

#include <glm/glm.hpp>

#include "camera/singh.h"

namespace pv {

// Canonical screen positions (x_s, y_s in [-1, 1] on the image, z_s in [0, 1]) of world points:
// pv_screen_from_clip(pv_singh_clip(singh, p, painted)) per point, or of the linear camera
// alone when singh.setup.x == 0. Agrees with that per-point twin to 1e-5 canonical units
// (tests/unit/test_cpu_projection.cpp; the only change is pow(t, k) as products for k = 1..4).
//   painted:     per point, its painted value for each camera (w[i / 4][i % 4]); empty = none,
//                as pv_zero_weights(). Otherwise one per point.
//   screen_out:  one per point.
//   weights_out: empty = not wanted; otherwise one per point, pv_singh_weights(singh, p, painted)
//                (all zero with no Singh cameras, as that function gives).
//   threads:     worker threads, the caller's included; 0 = std::thread::hardware_concurrency().
//                Small inputs run on the calling thread alone.
// Throws RuntimeFailure when a span's size does not match `world`.
void project_points(const PvCamera& linear, const PvSingh& singh, std::span<const glm::vec3> world,
                    std::span<const PvWeights> painted, std::span<glm::vec3> screen_out,
                    std::span<PvWeights> weights_out = {}, unsigned threads = 0);

// The widgets' projection: as above, with each point's weights pv_widget_weights(singh, widgets, p)
// (shaders/widgets.glsl, taken per point from the shared source) in place of Singh's influences,
// blended as singh.setup.z says (the widgets' set-up blends points, eq. 4). Agrees with
// pv_singh_clip_weighted of those weights as project_points does with pv_singh_clip.
void project_points(const PvSingh& singh, const PvWidgetBlock& widgets, std::span<const glm::vec3> world,
                    std::span<glm::vec3> screen_out, std::span<PvWeights> weights_out = {}, unsigned threads = 0);

}  // namespace pv
