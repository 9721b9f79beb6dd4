// polyview pano: the overlay an author chooses an SRF solution by (the paper's Fig. 9): the
// dewarped view with the shaded half-cuboid, the three faces meeting at O, drawn over it.
#pragma once

#include "image/image.h"
#include "pano/dewarped_view.h"
#include "pano/srf.h"

namespace pv {

// `view` is the dewarped view (linear premultiplied, exposure applied; shown over black). The
// faces are filled semi-transparently, x-z and y-z (blue) far to near, then x-y (orange: the
// plane objects stand on) over them, their edges outlined, and the axes O->X, O->Y, O->Z drawn red, green,
// blue with the clicked points labelled. Drawn with OpenCV on an 8-bit sRGB copy; returned as a
// linear opaque image for write_image.
Image draw_srf_overlay(const Image& view, const PinholeCamera& camera, const SrfSolution& solution,
                       const SrfClicks& clicks);

}  // namespace pv
