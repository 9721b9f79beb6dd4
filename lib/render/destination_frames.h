// polyview render: the widgets' destination areas drawn as frames, as the widgets paper's figures
// outline them (the red boxes of Figs. 3 and 6), into a rendered image and into the SVG export.
#pragma once

#include <string>
#include <vector>

#include "camera/widget_layout.h"
#include "image/image.h"
#include "scene/scene.h"

namespace pv {

// The boxes to frame: every widget's destination box of the layout, in scene order, except
// widgets left unplaced (no destination) and boxes with a non-finite corner.
std::vector<ScreenBox> destination_frame_boxes(const LayoutResult& layout);

// Draws each box (canonical screen space) as a frame of frames.width pixels centred on its outline,
// over the image's colour only (depth and extra channels untouched): each pixel's coverage by the
// frame, computed exactly, composites frames.color over the premultiplied RGBA with alpha 1.
void draw_destination_frames(Image& image, const std::vector<ScreenBox>& boxes, const DestinationFrames& frames);

// The same frames as SVG <rect> elements (no fill, stroke of the frame's colour and width) for an
// image of width x height pixels.
std::string destination_frames_svg(const std::vector<ScreenBox>& boxes, const DestinationFrames& frames, int width,
                                   int height);

}  // namespace pv
