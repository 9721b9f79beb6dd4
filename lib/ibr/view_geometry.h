// polyview ibr: the cameras of an object movie in its object frame (ORF): view directions from
// pan and tilt, camera centers on the acquisition sphere, rotations and intrinsic matrices.
#pragma once

#include <glm/glm.hpp>

#include "core/pan_tilt.h"
#include "ibr/object_movie.h"

namespace pv {

// Directions by pan and tilt (PanTilt, pan_tilt_direction: the unit vector from the ORF's origin
// towards the camera) are core/pan_tilt.h's, the program's one convention.

// The camera center C_i = rho * pan_tilt_direction (ORF).
glm::dvec3 camera_center(const ObjectMovie& om, const OmView& view);

// R_i of eq. 1: ORF -> camera coordinates (x right, y down, z forward, OpenCV's convention),
// rows r, -u, f: f = -pan_tilt_direction (the camera looks at the origin), u = d pan_tilt_direction /
// d tilt (so the image's up is the ORF's z projected, and at the poles the pan's meridian),
// r = f x u. A camera point is R_i (P - C_i).
glm::dmat3 camera_rotation(double pan_degrees, double tilt_degrees);

// K of eq. 1 from the view's intrinsics: [fx 0 cx; 0 fy cy; 0 0 1].
glm::dmat3 intrinsic_matrix(const Intrinsics& intrinsics);

// Pixel position of an ORF point seen by a camera (K, R, C); the point must be in front.
glm::dvec2 project_to_pixels(const glm::dmat3& K, const glm::dmat3& R, const glm::dvec3& center,
                             const glm::dvec3& point);

}  // namespace pv
