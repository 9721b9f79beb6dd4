// polyview eval: ground truth for the morph: a rectified view's inverse depth from the depth the
// renderer gives a captured view, and a prepared triangle of rendered views with true depths.
#pragma once

#include <vector>

#include "ibr/object_movie.h"
#include "ibr/prepared_triangle.h"
#include "ibr/rectification.h"
#include "ibr/view_triangulation.h"
#include "image/image.h"

namespace pv {

// s = 1/Z of rectified slot k (r.width x r.height; PreparedTriangle::inverse_depth) from
// `view`, the image of OM view r.views[k] with its depth (view depth along the camera's axis,
// ORF units, NaN where there is no surface: ViewRenderer::render). Each pixel with alpha > 0 and
// a depth is back-projected with K_i, R_i, C_i; its Z = Rectification::depth; the Z map is then
// warped by H_k (nearest: depths do not mix across edges). NaN outside the object.
// Throws InputError when the view has no depth or is not the view's size.
std::vector<float> true_inverse_depth(const ObjectMovie& om, const Rectification& r, int k, const Image& view);

// The triangle prepared from rendered views (`views[i]` = OM view i with depth, e.g. from
// ViewRenderer::render at its pan and tilt): the rectification, the originals as given, their
// warps, and the true inverse depths.
PreparedTriangle prepare_true_triangle(const ObjectMovie& om, const ViewTriangulation& t, int triangle,
                                       const std::vector<Image>& views);

}  // namespace pv
