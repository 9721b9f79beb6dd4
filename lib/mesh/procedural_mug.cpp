// The widgets paper's knotted mug: a thick-walled cup, a trefoil-knot tube lying inside it, and a
// handle that is an open trefoil (an overhand knot) whose two ends run into the cup's wall.

#include <cmath>
#include <numbers>

#include "mesh/mesh.h"
#include "mesh/mesh_build.h"
#include "mesh/procedural_tube.h"

namespace pv {

namespace {

// Cup dimensions before the final fit into [-1, 1]^3 (y up, cup axis = y).
constexpr double kOuterRadius = 0.5, kInnerRadius = 0.43, kBottom = -0.5, kTop = 0.5, kInnerBottom = -0.43;
constexpr int kCupSegments = 64;

// The trefoil knot k(t) = (sin t + 2 sin 2t, cos t - 2 cos 2t, -sin 3t), t in [0, 2 pi): it lies
// within radius 3 of the z axis and |z| <= 1; its strands stay 1.21 apart and its radius of
// curvature is at least 1.29, so a tube of radius 0.35 (in these units) never meets itself.
glm::dvec3 trefoil(double t) {
  return {std::sin(t) + 2.0 * std::sin(2.0 * t), std::cos(t) - 2.0 * std::cos(2.0 * t), -std::sin(3.0 * t)};
}
constexpr double kKnotTube = 0.35;

double lerp(double a, double b, double f) { return a + (b - a) * f; }

// The cup's profile: bottom disc, outer wall, flat rim, inner wall, inner floor, in five pieces
// (corner points repeat in the next piece so that corners shade sharp). 24 rings and 2 poles.
std::vector<mesh_detail::ProfilePiece> cup_profile() {
  using P = glm::dvec2;
  std::vector<mesh_detail::ProfilePiece> pieces(5);
  for (int i = 0; i <= 4; ++i) pieces[0].points.push_back(P(kOuterRadius * i / 4.0, kBottom));
  pieces[0].normal = {0, -1};
  for (int i = 0; i < 8; ++i) pieces[1].points.push_back(P(kOuterRadius, lerp(kBottom, kTop, i / 7.0)));
  pieces[1].normal = {1, 0};
  pieces[2].points = {P(kOuterRadius, kTop), P(kInnerRadius, kTop)};
  pieces[2].normal = {0, 1};
  for (int i = 0; i < 6; ++i) pieces[3].points.push_back(P(kInnerRadius, lerp(kTop, kInnerBottom, i / 5.0)));
  pieces[3].normal = {-1, 0};
  for (int i = 4; i >= 0; --i) pieces[4].points.push_back(P(kInnerRadius * i / 4.0, kInnerBottom));
  pieces[4].normal = {0, 1};
  return pieces;
}

// A trefoil lying flat on the cup's floor, filling most of its width: 151 rings of 16.
Mesh inner_knot() {
  constexpr int rings = 151;
  constexpr double scale = (kInnerRadius - 0.03) / (3.0 + kKnotTube);
  mesh_detail::TubeSpec spec;
  spec.radius = kKnotTube * scale;
  spec.sides = 16;
  spec.closed_loop = true;
  const double lift = kInnerBottom + (1.0 + kKnotTube) * scale + 0.01;  // rests just above the floor
  for (int i = 0; i < rings; ++i) {
    const glm::dvec3 k = trefoil(2.0 * std::numbers::pi * i / rings);
    spec.centre.push_back({scale * k.x, lift + scale * k.z, scale * k.y});
  }
  return mesh_detail::sweep_tube(spec);
}

// The handle: the trefoil cut open at one lobe, turned so that the lobe points at the cup
// (-x) and runs vertically there, scaled and placed so that the lobe reaches into the wall.
// The curve is kept where it lies outside the middle of the wall; the two cut ends, which
// carry the caps, are buried in the wall. 119 rings of 12.
Mesh handle() {
  constexpr int rings = 119;
  constexpr double scale = 0.09, wall_middle = 0.5 * (kOuterRadius + kInnerRadius);
  // Lobe at t = pi: k = (0, -3, 0), tangent along (1, 0, 1). Local axes: out = -y_k,
  // along = (x_k + z_k) / sqrt 2, side = out x along; they map to world -x, +y, -z.
  auto place = [&](double t) {
    const glm::dvec3 k = trefoil(t);
    const double out = -k.y, along = (k.x + k.z) / std::sqrt(2.0), side = (-k.x + k.z) / std::sqrt(2.0);
    const double tip_x = wall_middle - 0.06;  // where the (cut away) lobe tip would be
    return glm::dvec3(tip_x + scale * (3.0 - out), 0.05 + scale * along, -scale * side);
  };
  // The cut: the first parameter after the lobe where the curve leaves the wall's middle
  // (bisection: x grows monotonically away from the lobe here); by symmetry the other end.
  double lo = std::numbers::pi, hi = std::numbers::pi + 1.0;
  for (int i = 0; i < 60; ++i) (place(0.5 * (lo + hi)).x < wall_middle ? lo : hi) = 0.5 * (lo + hi);
  const double t0 = hi, t1 = 3.0 * std::numbers::pi - (hi - std::numbers::pi);
  mesh_detail::TubeSpec spec;
  spec.radius = kKnotTube * scale;
  spec.sides = 12;
  for (int i = 0; i < rings; ++i) spec.centre.push_back(place(lerp(t0, t1, static_cast<double>(i) / (rings - 1))));
  return mesh_detail::sweep_tube(spec);
}

// Centres the bounding box on the origin and scales the largest half-extent to 1.
void fit_unit_cube(Mesh& m) {
  const Bounds b = mesh_bounds(m);
  const glm::vec3 centre = 0.5f * (b.min + b.max);
  const glm::vec3 half = 0.5f * (b.max - b.min);
  const float s = 1.0f / std::max(half.x, std::max(half.y, half.z));
  for (glm::vec3& p : m.positions) p = (p - centre) * s;
}

}  // namespace

Mesh make_knotted_mug() {
  // The paper's mug has about 5,382 vertices; ours has exactly that many: the cup
  // 64 * 24 + 2 = 1,538, the inner knot 16 * 151 = 2,416, the handle 12 * 119 = 1,428.
  Mesh m = mesh_detail::revolve_profile(cup_profile(), kCupSegments);
  mesh_detail::append_mesh(m, inner_knot());
  mesh_detail::append_mesh(m, handle());
  fit_unit_cube(m);
  return m;
}

}  // namespace pv
