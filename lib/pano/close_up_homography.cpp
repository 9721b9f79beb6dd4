// The close-up's homography from four point pairs: the checks that name degenerate points, then an
// exact 4-point solve in double (each quadrilateral as the image of the projective basis), with
// Hartley's normalisation for conditioning. cv::getPerspectiveTransform works in float (5e-5 px at
// 1000 px), too coarse for the known-answer tests.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "pano/close_up.h"

namespace pv {
namespace {

constexpr double kPixelTolerance = 1.0;  // closer than this is "the same point" / "on one line"

struct PointSet {
  const char* name;   // "image_points" | "view_points"
  std::string image;  // where they were clicked, for messages
  const std::array<glm::dvec2, 4>& points;
  int width, height;
};

std::string point_text(const PointSet& s, int i) {
  char text[96];
  std::snprintf(text, sizeof(text), "%s[%d] (%g, %g)", s.name, i, s.points[i].x, s.points[i].y);
  return text;
}

std::string where(const PointSet& s, std::initializer_list<int> indices) {
  std::string out;
  for (int i : indices) out += (out.empty() ? "/" : ", /") + std::string(s.name) + "/" + std::to_string(i);
  return out;
}

// The smallest height of triangle abc: how far the farthest-off point is from the line through the others.
double smallest_height(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  const double twice_area = std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  const double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
  return longest > 0.0 ? twice_area / longest : 0.0;
}

void check_points(const PointSet& s, const std::string& source) {
  const std::string size = std::to_string(s.width) + "x" + std::to_string(s.height);
  for (int i = 0; i < 4; ++i) {
    const glm::dvec2 p = s.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      throw InputError(source, where(s, {i}),
                       point_text(s, i) + " is not a finite pixel position; expected finite pixels");
    if (p.x < -0.5 || p.y < -0.5 || p.x > s.width - 0.5 || p.y > s.height - 0.5)
      throw InputError(source, where(s, {i}),
                       point_text(s, i) + " is outside the " + size + " " + s.image + "; expected a pixel of it");
  }
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (glm::length(s.points[i] - s.points[j]) < kPixelTolerance)
        throw InputError(source, where(s, {i, j}),
                         "repeated points: " + point_text(s, i) + " and " + point_text(s, j) +
                             " are less than a pixel apart in the " + s.image + "; expected four distinct points");
  const int triples[4][3] = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
  for (const auto& t : triples) {
    const double h = smallest_height(s.points[t[0]], s.points[t[1]], s.points[t[2]]);
    if (h < kPixelTolerance) {
      char within[32];
      std::snprintf(within, sizeof(within), "%.2g", h);
      throw InputError(source, where(s, {t[0], t[1], t[2]}),
                       "collinear points: " + point_text(s, t[0]) + ", " + point_text(s, t[1]) + " and " +
                           point_text(s, t[2]) + " lie on one line (within " + within + " pixel) in the " + s.image +
                           ", so the four pairs do not determine a homography; expected four points "
                           "in general position, no three on a line");
    }
  }
}

// Translates the points' centroid to the origin and scales their mean distance from it to sqrt(2).
glm::dmat3 normalisation(const std::array<glm::dvec2, 4>& p) {
  const glm::dvec2 c = 0.25 * (p[0] + p[1] + p[2] + p[3]);
  double mean = 0.0;
  for (const glm::dvec2& q : p) mean += 0.25 * glm::length(q - c);
  const double k = std::sqrt(2.0) / mean;
  glm::dmat3 t(k);
  t[2] = glm::dvec3(-k * c.x, -k * c.y, 1.0);  // column-major: the third column is the translation
  return t;
}

// The matrix that sends e1, e2, e3 to (multiples of) q0, q1, q2 and (1, 1, 1) to q3.
glm::dmat3 from_basis(const std::array<glm::dvec3, 4>& q) {
  const glm::dmat3 a(q[0], q[1], q[2]);
  const glm::dvec3 l = glm::inverse(a) * q[3];
  return glm::dmat3(l.x * q[0], l.y * q[1], l.z * q[2]);
}

}  // namespace

glm::dmat3 close_up_homography(const CloseUp& c, const std::string& source) {
  validate_view(c.view, source);
  const PointSet image{"image_points", c.file.empty() ? "close-up" : "close-up " + c.file, c.image_points,
                       c.image.width, c.image.height};
  const PointSet view{"view_points", "view", c.view_points, c.view.width, c.view.height};
  check_points(image, source);
  check_points(view, source);

  // H = T_v^-1 B_v B_n^-1 T_n: both normalised quadrilaterals as images of the projective basis.
  const glm::dmat3 tn = normalisation(c.image_points), tv = normalisation(c.view_points);
  std::array<glm::dvec3, 4> qn, qv;
  for (int i = 0; i < 4; ++i) {
    qn[i] = tn * glm::dvec3(c.image_points[i], 1.0);
    qv[i] = tv * glm::dvec3(c.view_points[i], 1.0);
  }
  glm::dmat3 h = glm::inverse(tv) * from_basis(qv) * glm::inverse(from_basis(qn)) * tn;

  // A turn about C_P keeps every pair in front of both cameras (w of one sign) and is orientation
  // preserving (H ~ K_v R K_n^-1, det > 0 once w > 0).
  glm::dvec4 w;
  for (int i = 0; i < 4; ++i) w[i] = (h * glm::dvec3(c.image_points[i], 1.0)).z;
  const double mean_w = 0.25 * (w[0] + w[1] + w[2] + w[3]);
  for (int i = 0; i < 4; ++i)
    if (!(w[i] * mean_w > 0.0))
      throw InputError(source, "/view_points",
                       "the point orders cross: the homography through the four pairs folds the close-up over "
                       "its horizon at " +
                           point_text(view, i) +
                           "; expected the same points in the same order "
                           "in both images");
  h /= mean_w;
  if (!(glm::determinant(h) > 0.0))
    throw InputError(source, "/view_points",
                     "the view points are mirrored against the image points (clockwise in one, counter-clockwise "
                     "in the other); a close-up taken from C_P cannot be mirrored; expected the same order");
  return h;
}

}  // namespace pv
