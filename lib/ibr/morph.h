// polyview ibr: the t-DBVM morph (eq. 4 of the augmented-panoramas paper): a novel view of a
// prepared triangle for barycentric weights, by forward-warping its three rectified views.
#pragma once

#include <array>

#include <glm/glm.hpp>

#include "core/enum_names.h"
#include "ibr/object_movie.h"
#include "ibr/prepared_triangle.h"
#include "ibr/rectification.h"
#include "ibr/view_triangulation.h"
#include "image/image.h"

namespace pv {

// How the novel camera is turned after the rectified novel view is made (step 4, de-rectification).
enum class MorphRotation {
  Blended,  // the paper's: R_n = the normalised weighted sum of the three views' rotation quaternions
  Exact,    // the rotation of a captured view of direction C_n / |C_n|: it looks at the object's center
};
inline constexpr const char* kMorphRotationNames[] = {"blended", "exact"};
constexpr const auto& enum_names(MorphRotation) { return kMorphRotationNames; }

struct MorphOptions {
  // Samples of the three warped views blend where their depth is within this fraction of the
  // nearest one's at that pixel (Z <= Z_nearest * (1 + depth_tolerance)); farther ones are occluded.
  double depth_tolerance = 0.03;
  // Pixels with no sample from any view, between samples at most this many pixels apart along
  // both the row and the column, are holes inside the object and are filled from their neighbours.
  int hole_size = 3;
  MorphRotation rotation = MorphRotation::Blended;
  // The paper's: C_n lies inside the acquisition sphere, so the view is scaled by |C_n| / rho to
  // look as from rho C_n / |C_n|. false: the view from C_n itself (to compare with a camera there).
  bool scale_to_sphere = true;
};

// The novel camera for weights w (in the rectification's order) and what de-rectifies to it.
struct NovelCamera {
  glm::dvec3 center{0.0};    // C_n = sum w_k C_k, ORF: on the centers' plane, inside the sphere
  glm::dmat3 rotation{1.0};  // R_n: ORF -> novel camera (MorphOptions::rotation)
  double scale = 1.0;        // |C_n| / rho: the object is seen from rho C_n / |C_n|, so smaller (1 unscaled)
  glm::dmat3 K{1.0};         // the output intrinsics with fx, fy times `scale` about (cx, cy)
  // Pixel of the rectified novel view (the rectification's K and canvas) -> output pixel:
  // K R_n R_r^T K_r^-1.
  glm::dmat3 derectification{1.0};
};

NovelCamera novel_camera(const Rectification& r, const std::array<double, 3>& weights, const Intrinsics& output,
                         const MorphOptions& options = {});

// TriangleHit::weights are in the triangle's order (triangle.views); the morph takes them in the
// rectification's (slot k = rectification.views[k]). Throws InputError when the views differ.
std::array<double, 3> weights_in_rectification_order(const ViewTriangle& triangle, const Rectification& r,
                                                     const TriangleHit& hit);

// The novel view for `weights` (rectification order; each >= 0, summing to 1) as an `output`
// sized image: premultiplied linear RGBA, alpha = the object's coverage. Steps (novel_view_warp.h):
// 1. C_n = sum w_k C_k; rectified pixel p of view k moves to p + (fx, fy) (R_r (C_k - C_n))_xy s_k(p)
//    (eq. 4: p_n' = sum w_j p_j') and is de-rectified to the output (NovelCamera) in the same step.
// 2. Each view's pixel grid is rasterised there as a mesh with a depth test (larger s wins); an
//    output pixel's s gives back where its colour is in the view, sampled once from the original.
// 3. The three blend by w among the samples within depth_tolerance of the nearest, renormalised
//    where a view has none; holes up to hole_size pixels inside the object are filled.
// At a captured direction (a weight >= 1 - 1e-9) the view's original image is returned as it is.
// Throws InputError for weights that are negative or do not sum to 1 (within 1e-6), or
// images and maps of the wrong size.
Image morph_view(const PreparedTriangle& p, const std::array<double, 3>& weights, const Intrinsics& output,
                 const MorphOptions& options = {});

}  // namespace pv
