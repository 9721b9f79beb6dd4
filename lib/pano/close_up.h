// polyview pano: close-up shots taken from C_P with a narrower lens and the hop to them (the
// augmented-panoramas paper's browsing module): the homography from four point pairs, the close-up as
// a pinhole view (pan, tilt, focal), the interpolated view of a hop, and the close-up faded in over a view.
#pragma once

#include <array>
#include <glm/glm.hpp>
#include <string>

#include "image/image.h"
#include "pano/dewarped_view.h"

namespace pv {

struct CloseUp {
  std::string file;                             // for messages
  Image image;                                  // linear premultiplied RGBA (pv::read_image)
  std::array<glm::dvec2, 4> image_points = {};  // pixels in the close-up; (0, 0) = the first pixel's centre
  DewarpedView view;                            // the dewarped view the view_points were clicked in
  std::array<glm::dvec2, 4> view_points = {};   // pixels in that view, the same convention
};

// Close-up pixel -> view pixel: H maps homogeneous (x, y, 1), from the four pairs by an exact 4-point
// solve in double. H's scale is fixed so that the image points' centroid maps to w = 1 (in front of the
// view). Throws InputError(source, "/image_points/i" or "/view_points/i", why) when the view is invalid
// (validate_view), a point is not finite or outside its image, two points of one image are less than a
// pixel apart, three of one image's four lie on one line (within a pixel), or the pairs cannot come from a
// camera turning about C_P: their orders cross (the quadrilateral folds) or are mirrored.
glm::dmat3 close_up_homography(const CloseUp& close_up, const std::string& source);

// The close-up as a pinhole view from C_P (the paper: the image centre and the four corners mapped into
// the dewarped view): pan/tilt of the centre's ray, focal_px from the angles between the centre's ray
// and the four corners' rays (corners at the pixel edges, (-0.5, -0.5) .. (W - 0.5, H - 0.5); no roll),
// fov_y consistent with it, width/height = the close-up image's. Throws InputError(close_up.file, ...)
// when the image is empty, or H sends the centre to infinity or a corner 90 degrees or more off it.
DewarpedView close_up_view(const CloseUp& close_up, const glm::dmat3& homography);

// The view of a hop at progress t (clamped to [0, 1]) from `from` to the close-up's view, at `from`'s
// size: pan the short way round (result in (-180, 180]), tilt linear, focal_px linear from from's to the
// one giving from's height the close-up's vertical fov. t = 0 returns `from` as it is; t = 1 has the
// close-up's pan, tilt and vertical fov. focal_px is filled (> 0) and fov_y agrees with it.
DewarpedView hop_view(const DewarpedView& from, const DewarpedView& close_up, double t);

// Composites the close-up "over" `image` (a rendered view of camera `camera`, linear premultiplied RGBA)
// with opacity alpha (clamped to [0, 1]; <= 0 leaves the image untouched): each pixel's ray mapped into
// the close-up by K_n R_n of close_up_view, sampled bilinearly (cv::warpPerspective on the bounding box of
// the close-up's projected corners). Outside the close-up's image the border is transparent (premultiplied
// zero), so pixels there, or with rays behind the close-up camera, are unchanged; at its edge coverage
// falls off over a pixel. Throws InputError(close_up.file, "image", ...) when the close-up's size is not
// close_up_view's, InputError("", "image", ...) when `image` is not camera's size.
void composite_close_up(Image& image, const PinholeCamera& camera, const CloseUp& close_up,
                        const DewarpedView& close_up_view, double alpha);

}  // namespace pv
