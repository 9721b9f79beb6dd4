// polyview ibr: rectification of a triangle's three views (eq. 3 of the augmented-panoramas
// paper): one shared orientation R_r, homographies H_i = K R_r R_i^-1 K_i^-1, and the warped images.
#pragma once

#include <array>

#include <glm/glm.hpp>

#include "ibr/object_movie.h"
#include "ibr/view_triangulation.h"
#include "image/image.h"

namespace pv {

struct Rectification {
  // The triangle's views in the order the rectification uses: the x axis runs from C_views[0] to
  // C_views[1] (the paper's C1 -> C2). Of the six ways to label a triangle, the one whose R_r is
  // least rotated from the three views (largest sum of trace(R_r R_i^T)) is chosen.
  std::array<int, 3> views{0, 0, 0};
  std::array<glm::dvec3, 3> centers{};  // C_i, ORF
  // R_i (camera_rotation of each view's pan and tilt; at a pole the center alone does not give it).
  std::array<glm::dmat3, 3> view_rotations{};
  // R_r: ORF -> rectified camera coordinates (x right, y down, z forward). z is the normal of the
  // plane through the three centers, pointing at the object; x along C1 -> C2; y = z x x.
  glm::dmat3 rotation{1.0};
  // The rectified views' K: the first view's focal lengths, and a principal point and image size
  // that hold the three warped images whole (the bounding box of their warped corners, at most 4x
  // the first view's size per side). The paper keeps K; at 30-degree steps its frame would cut
  // the object off, and a shared translation changes no disparity.
  glm::dmat3 K{1.0};
  int width = 0, height = 0;  // of the rectified images, pixels
  // H_i (eq. 3): pixel of view i -> pixel of rectified view i, homogeneous.
  std::array<glm::dmat3, 3> homographies{};
  // Depth of an ORF point in every rectified view: the same for all three, since R_r's axis is
  // normal to the centers' plane. Then p_j' - p_i' = (fx, fy) * (R_r (C_i - C_j))_xy / Z.
  double depth(const glm::dvec3& point) const { return (rotation * (point - centers[0])).z; }
};

// The rectification of a triangle of `om`'s views.
Rectification rectify_triangle(const ObjectMovie& om, const ViewTriangle& triangle);

// Pixel of rectified view k of an ORF point (for checks and the morph).
glm::dvec2 rectified_pixel(const Rectification& r, int k, const glm::dvec3& point);

// `image` warped by `homography` (source pixel -> destination pixel) into width x height with
// OpenCV's warpPerspective: bilinear (samples placed to 1/32 pixel), premultiplied RGBA,
// transparent outside the source.
Image warp_image(const Image& image, const glm::dmat3& homography, int width, int height);

// The three views' images (read through the image module) warped to the rectified views, in
// the rectification's order.
std::array<Image, 3> rectify_images(const ObjectMovie& om, const Rectification& r);

}  // namespace pv
