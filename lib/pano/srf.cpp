// The SRF from four clicks (the augmented-panoramas paper, "Selecting a Shadow Reference Frame").
//
// Derivation. Unit rays r_O, r_X, r_Y, r_Z from C_P; O = r_O (scaled to 1000 at the end: every
// constraint is homogeneous), X = a r_X, Y = b r_Y, Z = c r_Z. Write ox = r_O.r_X, xy = r_X.r_Y
// and so on. The edges X - O, Y - O, Z - O are mutually orthogonal:
//   (X-O).(Y-O) = 0:  a b xy - a ox - b oy + 1 = 0   =>  b = N / Dy,  N = a ox - 1, Dy = a xy - oy
//   (X-O).(Z-O) = 0:                                  =>  c = N / Dz,  Dz = a xz - oz
//   (Y-O).(Z-O) = 0:  b c yz - b oy - c oz + 1 = 0;  times Dy Dz:
//                     N^2 yz - N oy Dz - N oz Dy + Dy Dz = 0,
// a quadratic A a^2 + B a + C = 0 with
//   A = ox^2 yz - ox (oy xz + oz xy) + xy xz,   B = -2 ox C,   C = yz - oy oz
// (C is the dot product of r_Y and r_Z projected on the plane normal to r_O). Its two roots are
// the Necker pair. Multiplying by Dy Dz may add a root where Dy or Dz vanishes (an edge end at
// infinity); such a root, and any with a, b or c <= 0 (an end behind C_P), is rejected.
#include "pano/srf.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "pano/srf_clicks.h"

namespace pv {
namespace {

std::string number(double v) {
  char s[32];
  std::snprintf(s, sizeof(s), "%.4g", v);
  return s;
}

struct Quadratic {
  double a2 = 0.0, a1 = 0.0, a0 = 0.0;
};

Quadratic srf_quadratic(const glm::dvec3& ro, const glm::dvec3& rx, const glm::dvec3& ry, const glm::dvec3& rz) {
  const double ox = glm::dot(ro, rx), oy = glm::dot(ro, ry), oz = glm::dot(ro, rz);
  const double xy = glm::dot(rx, ry), xz = glm::dot(rx, rz), yz = glm::dot(ry, rz);
  Quadratic q;
  q.a0 = yz - oy * oz;
  q.a1 = -2.0 * ox * q.a0;
  q.a2 = ox * ox * yz - ox * (oy * xz + oz * xy) + xy * xz;
  return q;
}

// The degrees between the clicked edges at O in the image, for the no-root message.
std::string edge_angles(const SrfClicks& k) {
  auto angle = [&](glm::dvec2 a, glm::dvec2 b) {
    return glm::degrees(std::acos(std::clamp(glm::dot(glm::normalize(a - k.o), glm::normalize(b - k.o)), -1.0, 1.0)));
  };
  return "XOY " + number(angle(k.x, k.y)) + ", XOZ " + number(angle(k.x, k.z)) + ", YOZ " + number(angle(k.y, k.z));
}

// The real roots (stable form: no cancellation between -B and the square root); none when the
// discriminant is negative beyond rounding.
std::vector<double> real_roots(const Quadratic& q, double& discriminant) {
  const double scale = q.a1 * q.a1 + std::abs(4.0 * q.a2 * q.a0);
  discriminant = q.a1 * q.a1 - 4.0 * q.a2 * q.a0;
  if (discriminant < -1e-12 * scale) return {};
  const double root = std::sqrt(std::max(discriminant, 0.0));
  if (std::abs(q.a2) <= 1e-14 * (std::abs(q.a1) + std::abs(q.a0)))  // linear: one root
    return q.a1 != 0.0 ? std::vector<double>{-q.a0 / q.a1} : std::vector<double>{};
  const double h = -0.5 * (q.a1 + (q.a1 >= 0.0 ? root : -root));
  if (h == 0.0) return {0.0};
  std::vector<double> roots = {h / q.a2, q.a0 / h};
  if (discriminant <= 0.0) roots.resize(1);
  return roots;
}

// The solution of one root a, or a reason to reject it.
bool solution_of_root(double a, const glm::dvec3 r[4], SrfSolution& s, std::string& why) {
  const double ox = glm::dot(r[0], r[1]), oy = glm::dot(r[0], r[2]), oz = glm::dot(r[0], r[3]);
  const double n = a * ox - 1.0, dy = a * glm::dot(r[1], r[2]) - oy, dz = a * glm::dot(r[1], r[3]) - oz;
  const std::string root = "root a = " + number(a * kSrfOriginDistance);
  if (std::abs(dy) < 1e-12 || std::abs(dz) < 1e-12) {
    why = root + " puts an edge end at infinity";
    return false;
  }
  const glm::dvec3 depths(a, n / dy, n / dz);
  const char* names[3] = {"X", "Y", "Z"};
  const char* depth_names[3] = {"a", "b", "c"};
  for (int k = 0; k < 3; ++k)
    if (!(depths[k] > 1e-9)) {
      why = root + " puts " + names[k] + " behind the panorama center";
      if (k > 0) why += std::string(" (") + depth_names[k] + " = " + number(depths[k] * kSrfOriginDistance) + ")";
      return false;
    }
  s.depths = depths * kSrfOriginDistance;
  s.origin = kSrfOriginDistance * r[0];
  glm::dvec3 edge[3];
  for (int k = 0; k < 3; ++k) {
    s.ends[k] = s.depths[k] * r[k + 1];
    edge[k] = s.ends[k] - s.origin;
    s.edge_lengths[k] = glm::length(edge[k]);
  }
  s.right_handed = glm::dot(glm::cross(edge[0], edge[1]), edge[2]) > 0.0;
  const glm::dvec3 z = glm::normalize(edge[2]) * (s.right_handed ? 1.0 : -1.0);
  s.rotation = glm::dmat3(glm::normalize(edge[0]), glm::normalize(edge[1]), z);
  s.orthogonality_error_degrees = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      const double c = glm::dot(edge[i], edge[j]) / (s.edge_lengths[i] * s.edge_lengths[j]);
      s.orthogonality_error_degrees = std::max(s.orthogonality_error_degrees, glm::degrees(std::asin(std::abs(c))));
    }
  return true;
}

}  // namespace

SrfResult solve_srf(const PinholeCamera& camera, const SrfClicks& clicks, const std::string& source) {
  check_srf_clicks(camera, clicks, source);
  const glm::dvec3 r[4] = {ray_of_pixel(camera, clicks.o), ray_of_pixel(camera, clicks.x),
                           ray_of_pixel(camera, clicks.y), ray_of_pixel(camera, clicks.z)};
  double discriminant = 0.0;
  const std::vector<double> roots = real_roots(srf_quadratic(r[0], r[1], r[2], r[3]), discriminant);
  const std::string no_cuboid = "no cuboid fits these clicks: the rays cannot meet the constraints (";
  if (roots.empty())
    throw InputError(source, "",
                     no_cuboid + "no three mutually perpendicular edges from O project onto the clicked edges " +
                         "from this viewpoint: the quadratic in a has no real root, discriminant " +
                         number(discriminant) + "; image angles at O: " + edge_angles(clicks) +
                         " degrees); expected the corner of a box");
  SrfResult result;
  for (double a : roots) {
    SrfSolution s;
    std::string why;
    if (solution_of_root(a, r, s, why))
      result.solutions.push_back(s);
    else
      result.rejected.push_back(why);
  }
  if (result.solutions.empty()) {
    std::string reasons;
    for (const std::string& why : result.rejected) {
      if (!reasons.empty()) reasons += "; ";
      reasons += why;
    }
    throw InputError(source, "", no_cuboid + reasons + "); expected edge ends in front of the panorama center");
  }
  // Right-handed first: the default, as in the paper's Fig. 9(b).
  std::stable_sort(result.solutions.begin(), result.solutions.end(),
                   [](const SrfSolution& p, const SrfSolution& q) { return p.right_handed && !q.right_handed; });
  result.default_solution = 0;
  return result;
}

}  // namespace pv
