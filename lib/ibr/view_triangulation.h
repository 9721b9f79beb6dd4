// polyview ibr: the spherical triangulation of an object movie's view directions, and for a
// desired direction its triangle and the barycentric weights of t-DBVM (the three nearest views).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ibr/captured_range.h"
#include "ibr/object_movie.h"

namespace pv {

// Three views, counter-clockwise seen from outside the sphere.
struct ViewTriangle {
  std::array<int, 3> views{0, 0, 0};
  glm::dvec3 normal{0.0};  // unit, outward: the plane of the three camera centers is normal . x = offset
  double offset = 0.0;     // > 0 (the origin is inside the plane's half-space)
};

struct ViewTriangulation {
  std::string source;                  // the manifest, for messages
  std::vector<glm::dvec3> directions;  // unit, one per view (index = view index)
  std::vector<ViewTriangle> triangles;
  CapturedRange range;
};

// The triangulation (see view_triangulation.cpp for the method and why it is right):
// 1. the convex hull of the unit view directions (Qhull, triangulated output), which for points
//    on a sphere is their spherical Delaunay triangulation;
// 2. a hull face is kept when (a) the origin is strictly inside its plane (so its central
//    projection onto the sphere is a proper spherical triangle; kept faces then never overlap)
//    and (b) its outward normal, the center of its circumscribed circle on the sphere, lies in
//    the captured range. Faces that span the uncaptured part (a hole in pan, the caps above the
//    top row and below the bottom row, the flat sides of a partial range) have their circle's
//    center there and are dropped.
// The covered region is bounded by great-circle arcs between neighbouring boundary views.
// Throws InputError (naming `source`) for fewer than 3 views or views on one circle.
ViewTriangulation triangulate_directions(const std::vector<PanTilt>& directions, const std::string& source);
ViewTriangulation triangulate_views(const ObjectMovie& om);

// Where a desired direction meets the triangulation: the triangle whose spherical triangle holds
// it, and the barycentric coordinates (weights[k] for views[k]) of the ray's hit point on the
// plane of its three camera centers: each in [0, 1], summing to 1, 1 at a captured view.
struct TriangleHit {
  int triangle = -1;
  std::array<double, 3> weights{0.0, 0.0, 0.0};
};

// The hit, or nothing when the direction is outside every triangle. Points on a shared edge go
// to the first triangle in order (weights down to -1e-12 count as inside).
std::optional<TriangleHit> find_triangle(const ViewTriangulation& t, const glm::dvec3& direction);

// The hit for pan and tilt in degrees; outside, an InputError stating the captured range.
TriangleHit locate_direction(const ViewTriangulation& t, double pan_degrees, double tilt_degrees);

}  // namespace pv
