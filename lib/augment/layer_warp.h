// polyview augment: an image warped by a homography onto the part of the browsing view it covers,
// and the two ways a layer joins the view: "over" (the object layer, premultiplied) and darkening
// by its alpha (the shadow layer).
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "image/image.h"

namespace pv {

struct WarpedLayer {
  int x0 = 0, y0 = 0, width = 0, height = 0;  // where it lies in the view; empty when nothing shows
  std::vector<float> rgba;                    // width*height*4, premultiplied linear
};

// Warps `source` (premultiplied RGBA) by `homography` (source pixel -> view pixel, pixel centers at
// integers) into a view of view_width x view_height: bilinear, over the bounding box of the
// source's corners. When the source is minified it is first reduced by area (no aliasing). Empty
// when a corner is not in front of the camera (the homography's w <= 0) or the box misses the view.
// `blur_sigma` > 0 blurs the source first (pixels of the source).
WarpedLayer warp_layer(const Image& source, const glm::dmat3& homography, int view_width, int view_height,
                       double blur_sigma = 0.0);

// view = layer + (1 - layer alpha) view, both premultiplied.
void composite_over(Image& view, const WarpedLayer& layer);

// view rgb *= 1 - opacity * layer alpha (the view's alpha is kept).
void darken(Image& view, const WarpedLayer& layer, double opacity);

}  // namespace pv
