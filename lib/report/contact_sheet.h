// polyview report: contact sheets of a frame sequence: thumbnails in a grid, each labelled (its
// file name) in a band below it, drawn in linear light; labels by OpenCV's Hershey font.
#pragma once

#include <string>

#include "image/image.h"

namespace pv {

// Where everything goes on the sheet, in pixels. Cells are thumb_width x (thumb_height +
// label_height), `gap` apart and from the sheet's edges, filled row by row.
struct ContactSheetLayout {
  int frames = 0, columns = 0, rows = 0;
  int thumb_width = 0, thumb_height = 0;  // the box each frame is scaled into, aspect kept
  int label_height = 20;                  // the band below each thumbnail
  int gap = 8;
  int width = 0, height = 0;  // the whole sheet
};

// The layout for `frames` frames of the first frame's size scaled to `thumb_width`; columns <= 0
// picks ceil(sqrt(frames)), and never more columns than frames.
ContactSheetLayout contact_sheet_layout(int frames, int columns, int thumb_width, int frame_width, int frame_height);

// The empty sheet: opaque dark grey.
Image blank_contact_sheet(const ContactSheetLayout& layout);

// Draws frame `index` (scaled to fit its cell's thumbnail box, centered, composited over the
// sheet) and its label (shortened from the front with "..." when too wide) into `sheet`.
void place_contact_thumbnail(Image& sheet, const ContactSheetLayout& layout, int index, const Image& frame,
                             const std::string& label);

}  // namespace pv
