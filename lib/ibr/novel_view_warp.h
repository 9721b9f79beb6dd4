// polyview ibr: the warp and blend of the t-DBVM morph (morph.h): the three rectified views
// forward-warped by their inverse depths to the novel camera, blended by weight among the nearest.
#pragma once

#include <array>

#include <glm/glm.hpp>

#include "ibr/morph.h"
#include "ibr/prepared_triangle.h"
#include "image/image.h"

namespace pv {

struct NovelWarp {
  // How far rectified view k's pixels move per unit inverse depth: (fx, fy) (R_r (C_k - C_n))_xy,
  // so pixel p of view k is at p + shifts[k] s_k(p) in the rectified novel view (eq. 4).
  std::array<glm::dvec2, 3> shifts{};
  glm::dmat3 derectification{1.0};  // rectified novel pixel -> output pixel (NovelCamera)
  int width = 0, height = 0;        // of the output
  double magnification = 1.0;       // output pixels per rectified pixel (about: the focal lengths' ratio)
};

// The novel view, width x height, premultiplied linear RGBA. Each view's object pixels (alpha >
// 0 in p.rectified[k], s from p.inverse_depth[k]) are placed at D (p + shift s) and rasterised
// as a mesh of the pixel grid with a depth test; a pixel's s gives back where its colour is,
// sampled once, bilinearly, from the original view (through H_k^-1). `weights` in the
// rectification's order. The inputs are checked by morph_view.
Image warp_to_novel_view(const PreparedTriangle& p, const NovelWarp& warp, const std::array<double, 3>& weights,
                         const MorphOptions& options);

}  // namespace pv
