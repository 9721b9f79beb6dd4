// Spherical triangulation of the view directions: Qhull's convex hull, then the faces that span
// the uncaptured part removed.
//
// Why a hull, and why it is right. For points on a sphere the faces of their convex hull are
// exactly the spherical Delaunay triangles: a face's plane cuts the sphere in the face's
// circumscribed circle, and no view lies outside that plane, i.e. inside the circle. Qhull is
// Debian's well-kept hull library; the hull of a few hundred directions is instant, and its
// handling of co-circular views (every quad of a pan/tilt grid is an isosceles trapezoid, so
// its four views are co-circular) is tested; hand-written code would have to redo that.
//
// Which faces are kept. A ray from the origin leaves the convex hull at most once, through a
// face whose plane has the origin strictly on its inner side ("front" faces). So the central
// projections of front faces never overlap, and when the origin is inside the hull (views that
// surround it) they tile the whole sphere. A pan/tilt grid that covers only part of the sphere
// adds faces that do not belong to it: the flat face of the top (bottom) row, whose circle is
// that row's latitude circle, centered at the pole; the faces across a hole in pan, whose
// circles are centered in the hole; and, for a range smaller than a hemisphere, the back of the
// hull, whose normals point away from the views. A face's outward normal is the center of its
// circumscribed circle on the sphere; a face between neighbouring views of the range has that
// center inside the range (for a grid cell, on its pan bisector between its two rows), while
// each of the others has it outside. So a face is kept when it is a front face and its normal is
// in the captured range: the kept faces cover the range bounded by great-circle arcs between
// neighbouring boundary views, with no overlaps, and nothing beyond it. (Along a row of constant
// tilt other than the equator such an arc sags from the latitude circle by up to about 1 degree
// at 30 degree pan steps: directions in that sliver are outside.)
//
// The alternative, a planar Delaunay triangulation in (pan, tilt), would need the pan's wrap
// and the poles handled apart, and its triangles (straight in pan/tilt) are not the spherical
// triangles the weights are computed on, so it could fold near the poles.
#include "ibr/view_triangulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include "core/error.h"

namespace pv {
namespace {

constexpr double kFrontEpsilon = 1e-9;    // a plane this close to the origin is not a front face
constexpr double kRangeTolerance = 1e-6;  // degrees
constexpr double kEdgeTolerance = 1e-12;  // barycentric weights down to this count as inside

struct HullFace {
  std::array<int, 3> vertices;
  glm::dvec3 normal;  // outward unit
  double offset;      // normal . x = offset on the plane
};

// Qhull's triangulated hull ("Qt"). Throws InputError with Qhull's message when the points span
// no volume (all views on one circle).
std::vector<HullFace> convex_hull(const std::vector<glm::dvec3>& points, const std::string& source) {
  std::vector<coordT> coords;
  for (const glm::dvec3& p : points) coords.insert(coords.end(), {p.x, p.y, p.z});
  char* error_text = nullptr;
  size_t error_size = 0;
  FILE* errors = open_memstream(&error_text, &error_size);
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, errors);
  char options[] = "qhull Qt";
  const int code = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False, options, nullptr, errors);
  std::vector<HullFace> faces;
  if (code == 0) {
    facetT* facet;
    FORALLfacets {
      HullFace face{};
      int k = 0;
      vertexT *vertex, **vertexp;
      FOREACHvertex_(facet->vertices) if (k < 3) face.vertices[k++] = qh_pointid(qh, vertex->point);
      if (k != 3) continue;
      face.normal = {facet->normal[0], facet->normal[1], facet->normal[2]};
      face.offset = -facet->offset;  // Qhull: normal . x + offset = 0
      faces.push_back(face);
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  std::fclose(errors);
  const std::string message = error_text ? error_text : "";
  std::free(error_text);
  if (code != 0) {
    const std::string first_line = message.substr(0, message.find('\n'));
    throw InputError(source, "/views",
                     "the view directions span no solid angle (all on one circle, e.g. a "
                     "single-tilt object movie); expected views at two or more tilts for t-DBVM [qhull: " +
                         first_line + "]");
  }
  return faces;
}

// Orders a face's vertices counter-clockwise seen from outside (along its outward normal).
void orient(HullFace& face, const std::vector<glm::dvec3>& points) {
  const glm::dvec3 &a = points[face.vertices[0]], &b = points[face.vertices[1]], &c = points[face.vertices[2]];
  if (glm::dot(glm::cross(b - a, c - a), face.normal) < 0.0) std::swap(face.vertices[1], face.vertices[2]);
}

}  // namespace

ViewTriangulation triangulate_directions(const std::vector<PanTilt>& directions, const std::string& source) {
  ViewTriangulation t;
  t.source = source;
  if (directions.size() < 3)
    throw InputError(source, "/views",
                     "has " + std::to_string(directions.size()) +
                         " views; expected at least 3 directions, not all on one circle, for t-DBVM");
  for (const PanTilt& d : directions) t.directions.push_back(pan_tilt_direction(d.pan, d.tilt));
  t.range = captured_range(directions);
  for (HullFace& face : convex_hull(t.directions, source)) {
    const bool front = face.offset > kFrontEpsilon;
    if (!front || !in_captured_range(t.range, face.normal, kRangeTolerance)) continue;
    orient(face, t.directions);
    const glm::dvec3 &a = t.directions[face.vertices[0]], &b = t.directions[face.vertices[1]],
                     &c = t.directions[face.vertices[2]];
    if (glm::length(glm::cross(b - a, c - a)) < 1e-14) continue;  // a zero-area piece of a merged facet covers nothing
    t.triangles.push_back({face.vertices, face.normal, face.offset});
  }
  return t;
}

ViewTriangulation triangulate_views(const ObjectMovie& om) {
  std::vector<PanTilt> directions;
  for (const OmView& v : om.views) directions.push_back({v.pan, v.tilt});
  return triangulate_directions(directions, om.manifest);
}

std::optional<TriangleHit> find_triangle(const ViewTriangulation& t, const glm::dvec3& direction) {
  const glm::dvec3 d = glm::normalize(direction);
  for (size_t i = 0; i < t.triangles.size(); ++i) {
    const ViewTriangle& tri = t.triangles[i];
    const double along = glm::dot(tri.normal, d);
    if (!(along > 0.0)) continue;  // the ray leaves through front faces only
    const glm::dvec3 hit = d * (tri.offset / along);
    // Barycentric coordinates by sub-triangle areas (signed along the normal).
    const glm::dvec3 &a = t.directions[tri.views[0]], &b = t.directions[tri.views[1]], &c = t.directions[tri.views[2]];
    const double area = glm::dot(glm::cross(b - a, c - a), tri.normal);
    const double w0 = glm::dot(glm::cross(b - hit, c - hit), tri.normal) / area;
    const double w1 = glm::dot(glm::cross(c - hit, a - hit), tri.normal) / area;
    const double w2 = 1.0 - w0 - w1;
    if (w0 < -kEdgeTolerance || w1 < -kEdgeTolerance || w2 < -kEdgeTolerance) continue;
    // On an edge a weight may come out as -1e-13: clamp to [0, 1] and keep the sum 1.
    std::array<double, 3> w{std::max(w0, 0.0), std::max(w1, 0.0), std::max(w2, 0.0)};
    const double sum = w[0] + w[1] + w[2];
    return TriangleHit{static_cast<int>(i), {w[0] / sum, w[1] / sum, w[2] / sum}};
  }
  return std::nullopt;
}

TriangleHit locate_direction(const ViewTriangulation& t, double pan_degrees, double tilt_degrees) {
  if (auto hit = find_triangle(t, pan_tilt_direction(pan_degrees, tilt_degrees))) return *hit;
  char where[96];
  std::snprintf(where, sizeof(where), "pan %.6g, tilt %.6g", pan_degrees, tilt_degrees);
  throw InputError(t.source, "",
                   std::string(where) + " is outside the captured range (" + describe_range(t.range) +
                       ", bounded by great-circle arcs between the outermost views); expected a direction inside it");
}

}  // namespace pv
