// polyview ibr: disparity of a rectified pair — OpenCV's semi-global matching, a left-right
// consistency check, and anchor points (corners matched along the epipolar line, held fixed).
#pragma once

#include <cstdint>
#include <vector>

#include "image/image.h"

namespace pv {

// A single-channel image, top row first. Values are 0..1 (8-bit input is
// divided by 255).
struct GrayImage {
  int width = 0;
  int height = 0;
  std::vector<float> values;  // width*height
};

// Per pixel: nonzero = inside the object. Empty = every pixel.
using Mask = std::vector<std::uint8_t>;

struct DisparityOptions {
  // Search range, pixels: d = x_left - x_right in [min_disparity, min_disparity
  // + num_disparities).
  int min_disparity = 0;
  int num_disparities = 64;   // rounded up to a multiple of 16 for SGBM
  int block_size = 5;         // SGBM matching window, pixels (odd)
  int uniqueness = 10;        // SGBM: percent margin of the best cost over the second
  float lr_tolerance = 1.0f;  // left-right check: |d_L(x) - d_R(x - d_L(x))| <= this, pixels
  // Anchors: corners of the left image (goodFeaturesToTrack) matched along the
  // same row of the right image by normalised cross-correlation, kept when the
  // match is distinct and matching back from the right lands within
  // anchor_tolerance of the corner.
  bool anchors = true;
  int max_anchors = 3000;
  double corner_quality = 0.005;  // goodFeaturesToTrack's quality level
  double corner_distance = 4.0;   // minimum distance between corners, pixels
  int anchor_window = 11;         // NCC window, pixels (odd)
  float anchor_min_ncc = 0.9f;    // best NCC at least this
  float anchor_margin = 0.05f;    // best NCC over the best outside +-2 px of it, at least this
  float anchor_tolerance = 1.0f;  // back-match consistency, pixels
  // Refinement: an edge-aware global smoothing (ximgproc's fast global
  // smoother) of the consistent SGBM disparities, confidence-weighted, which
  // fills what the check rejected. Anchors carry anchor_weight times a pixel's
  // confidence there, reject SGBM pixels of their colour within anchor_radius
  // that disagree with them by more than anchor_reject, and are written back
  // exactly afterwards (hard constraints).
  bool refine = true;
  double smooth_lambda = 60.0;      // smoothness weight of the global smoother
  double smooth_sigma_color = 5.0;  // edge sensitivity, 8-bit grey levels
  float anchor_weight = 20.0f;
  int anchor_radius = 7;       // pixels
  float anchor_reject = 3.0f;  // pixels
  float anchor_color = 0.06f;  // grey difference (0..1) still "of their colour"
};

// A corner of the left view and its match in the right view, on the same row.
struct Anchor {
  float x = 0, y = 0;   // left pixel (corner position, sub-pixel)
  float disparity = 0;  // x_left - x_right, pixels, sub-pixel
  float ncc = 0;        // best normalised cross-correlation
};

struct DisparityResult {
  int width = 0, height = 0;
  // Left view's disparity, pixels (x_left - x_right); NaN where unknown
  // (outside the mask, or rejected and not refined).
  std::vector<float> disparity;
  // 1 where the value is an SGBM value that passed the left-right check (or an
  // anchor), 0 where it was filled by the refinement or is unknown.
  std::vector<std::uint8_t> checked;
  std::vector<Anchor> anchors;  // the anchors kept (empty when options.anchors is off)
  int corners = 0;              // corners detected before matching
  int consistent_pixels = 0;    // SGBM pixels that passed the left-right check
};

// Disparity of the left view of a rectified pair (same size, rows are epipolar
// lines). Throws InputError for empty images or bad options; RuntimeFailure (a
// broken invariant) for images of different sizes, or values or masks that are
// not width*height.
DisparityResult compute_disparity(const GrayImage& left, const GrayImage& right, const DisparityOptions& options = {},
                                  const Mask& left_mask = {}, const Mask& right_mask = {});

// Both views of a pair as reference from the same two SGBM runs: `left` is
// compute_disparity's result; `right` (when `both`) the right view's, with the
// same sign (x_left - x_right at right pixels) and anchors in right pixels.
struct PairDisparity {
  DisparityResult left, right;
};
PairDisparity compute_pair_disparity(const GrayImage& left, const GrayImage& right, const DisparityOptions& options,
                                     const Mask& left_mask, const Mask& right_mask, bool both = true);

// The anchors alone (what compute_disparity holds fixed).
std::vector<Anchor> match_anchors(const GrayImage& left, const GrayImage& right, const DisparityOptions& options = {},
                                  const Mask& left_mask = {}, const Mask& right_mask = {}, int* corners = nullptr);

// The baseline: plain cv::StereoSGBM with the options' matching parameters and its own
// left-right check (disp12MaxDiff 1), no refinement; NaN where it gives nothing.
std::vector<float> plain_sgbm_disparity(const GrayImage& left, const GrayImage& right,
                                        const DisparityOptions& options = {});

// Grey from 8-bit pixels with `channels` interleaved channels (1, 3 or 4;
// RGB(A) -> luma).
GrayImage gray_from_u8(const std::uint8_t* pixels, int width, int height, int channels);
// Grey (luma of the straight, not premultiplied, colour) of a polyview image.
// InputError when it is empty; RuntimeFailure when rgba is not width*height*4.
GrayImage gray_from_image(const Image& image);

}  // namespace pv
