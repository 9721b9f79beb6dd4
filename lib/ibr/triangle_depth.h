// polyview ibr: the three-view depth of a rectified triangle (t-DBVM's
// disparity step): one inverse-depth map per rectified view, from SGBM with
// anchors on each pair turned so its baseline is horizontal, fused across the
// two partners and checked against the third view.
#pragma once

#include <array>
#include <vector>

#include "ibr/disparity.h"
#include "ibr/rectification.h"
#include "image/image.h"

namespace pv {

struct TriangleDepthOptions {
  // Matching of each pair (min_disparity and num_disparities are set per pair from the geometry,
  // see triangle_depth.cpp). The refinement's smoothness is much weaker than a stereo pair's
  // default (lambda 5, not 60): on rendered object movies, whose surfaces are smooth and shaded
  // rather than textured, it keeps the depth of thin parts and silhouettes (the t-DBVM benchmark:
  // +1.0 dB PSNR on the bunny, +0.3 dB on the dragon at 30-degree steps).
  DisparityOptions matching = [] {
    DisparityOptions m;
    m.smooth_lambda = 5.0;
    return m;
  }();
  // A pair's search range at matching resolution, pixels: a pair whose range is
  // wider is matched on images scaled down until it fits (30-degree steps give
  // ~300 px at 640x480).
  int max_disparities = 256;
  // The object's radius, estimated from the widest angle of the masks about
  // the direction to the object's center, is enlarged by this for the range.
  double radius_margin = 1.15;
  // Two estimates agree, and a pixel is consistent with a partner view, within
  // this many pixels along the triangle's longest baseline.
  float consistency_tolerance = 1.5f;
};

struct PairDepthStats {
  std::array<int, 2> slots{0, 0};              // the pair's rectification slots: the left view, the right view
  double scale = 1.0;                          // matching resolution / rectified resolution
  int width = 0, height = 0;                   // of the matching canvas
  int min_disparity = 0, num_disparities = 0;  // at matching resolution
  int anchors = 0;                             // both views' anchors
};

struct TriangleDepthStats {
  std::array<PairDepthStats, 3> pairs;
  std::array<int, 3> pixels{};               // object pixels (alpha > 0) per view
  std::array<int, 3> checked{};              // of them, with a checked estimate that the partners confirm
  std::array<int, 3> rejected{};             // checked estimates the partner views contradicted
  std::array<int, 3> anchors{};              // three-view anchors (triangle_anchors.h) per view
  std::array<int, 3> rejected_by_anchors{};  // confirmed estimates an anchor
                                             // nearby contradicted
  double object_radius = 0.0;                // estimated, ORF units
};

// The inverse depth s = 1/Z (ORF units^-1, NaN outside the object) of each
// rectified view (PreparedTriangle::inverse_depth): per pair (0,1), (0,2),
// (1,2), both views' disparities by compute_pair_disparity; per view, its two
// estimates fused (agreeing checked ones averaged by baseline, a lone checked
// one taken); a checked estimate that lands outside a partner's mask or in
// front of what the partner sees there is dropped; anchors matched across the
// three views (when options.matching.anchors) reject disagreeing estimates of
// their grey level nearby and are held fixed with weight anchor_weight; what is
// left is filled by the same confidence-weighted edge-aware smoothing as a
// pair's refinement. Throws InputError for images that are not the
// rectification's size.
std::array<std::vector<float>, 3> triangle_inverse_depth(const Rectification& r, const std::array<Image, 3>& rectified,
                                                         const TriangleDepthOptions& options = {},
                                                         TriangleDepthStats* stats = nullptr);

}  // namespace pv
