// polyview ibr: anchor points of a rectified triangle, matched across its three
// views at once: a corner of one view and the inverse depth s at which its
// window matches both partner views (each at p + b_kj s, along its own
// baseline), so a match must hold along two directions.
#pragma once

#include <array>
#include <vector>

#include <opencv2/core.hpp>

#include "ibr/disparity.h"
#include "ibr/rectification.h"

namespace pv {

struct TriangleAnchor {
  int view = 0;        // the rectification slot whose corner it is
  int x = 0, y = 0;    // the corner's pixel in that view
  float s = 0.0f;      // inverse depth (ORF units^-1), sub-step
  float score = 0.0f;  // the lower of the two partners' normalised cross-correlations
};

// Corners of each view (goodFeaturesToTrack with options' max_anchors, at most
// 1000, corner_quality and corner_distance, inside the mask eroded by the
// window) swept over s in [s_min, s_max] in steps that move the longest partner
// a pixel (then a parabola through the peak); a corner is kept when its best
// score (the lower of the two NCCs, anchor_window wide) is at least
// anchor_min_ncc, beats every score more than 2 px away by anchor_margin, and
// both partners' windows lie in their masks. grey: 8-bit views; masks: 8-bit,
// nonzero = object.
std::vector<TriangleAnchor> match_triangle_anchors(const Rectification& r, const std::array<cv::Mat, 3>& grey,
                                                   const std::array<cv::Mat, 3>& masks, double s_min, double s_max,
                                                   const DisparityOptions& options);

}  // namespace pv
