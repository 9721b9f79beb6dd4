// polyview ibr: what t-DBVM needs of one triangle of views to morph a novel view (eq. 4): its
// rectification, the three views warped to it, and one inverse-depth map per rectified view.
// `polyview om prepare` computes these once (triangle_depth.h) and caches the depth maps.
#pragma once

#include <array>
#include <vector>

#include "ibr/rectification.h"
#include "image/image.h"

namespace pv {

struct PreparedTriangle {
  int triangle = -1;  // index in the OM's ViewTriangulation
  Rectification rectification;
  // In the rectification's order (rectification.views[k] is the OM view of slot k):
  std::array<Image, 3> originals;  // the views as captured (read_image: premultiplied linear RGBA)
  std::array<Image, 3> rectified;  // warped by H_k to rectification.width x height
  // Per rectified pixel of view k: s = 1/Z (ORF units^-1), Z the depth every rectified view
  // shares (Rectification::depth). NaN where the view has no object. Pixel p of view k is seen
  // in view j at p + (fx, fy) * (R_r (C_k - C_j))_xy * s.
  std::array<std::vector<float>, 3> inverse_depth;
};

}  // namespace pv
