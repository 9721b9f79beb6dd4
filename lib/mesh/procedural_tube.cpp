// Sweeping a circle along a curve without twist, and revolving a profile about the y axis.

#include <cmath>
#include <numbers>

#include "mesh/procedural_tube.h"

namespace pv::mesh_detail {

namespace {

struct Frames {
  std::vector<glm::dvec3> tangent, normal;  // per sample; binormal = tangent x normal
};

// Central-difference tangents (one-sided at the ends of an open curve).
std::vector<glm::dvec3> tangents(const std::vector<glm::dvec3>& c, bool loop) {
  const std::size_t n = c.size();
  std::vector<glm::dvec3> t(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t prev = i > 0 ? i - 1 : (loop ? n - 1 : 0);
    const std::size_t next = i + 1 < n ? i + 1 : (loop ? 0 : n - 1);
    t[i] = glm::normalize(c[next] - c[prev]);
  }
  return t;
}

// Any unit vector perpendicular to t: t crossed with the axis it is least aligned with.
glm::dvec3 perpendicular(const glm::dvec3& t) {
  const glm::dvec3 a = glm::abs(t);
  const glm::dvec3 axis =
      a.x <= a.y && a.x <= a.z ? glm::dvec3(1, 0, 0) : (a.y <= a.z ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1));
  return glm::normalize(glm::cross(t, axis));
}

// Double reflection (Wang, Jüttler, Zheng, Liu 2008, Algorithm 1): the normal carried from
// sample (x0, t0, r0) to (x1, t1) by reflecting in the chord's bisector plane, then in the plane
// that maps the reflected tangent onto t1. Fourth-order accurate rotation-minimising transport.
glm::dvec3 transport(const glm::dvec3& x0, const glm::dvec3& t0, const glm::dvec3& r0, const glm::dvec3& x1,
                     const glm::dvec3& t1) {
  const glm::dvec3 v1 = x1 - x0;
  const double c1 = glm::dot(v1, v1);
  if (c1 == 0.0) return r0;
  const glm::dvec3 rl = r0 - (2.0 / c1) * glm::dot(v1, r0) * v1;
  const glm::dvec3 tl = t0 - (2.0 / c1) * glm::dot(v1, t0) * v1;
  const glm::dvec3 v2 = t1 - tl;
  const double c2 = glm::dot(v2, v2);
  const glm::dvec3 r1 = c2 < 1e-24 ? rl : rl - (2.0 / c2) * glm::dot(v2, rl) * v2;
  return glm::normalize(r1 - glm::dot(r1, t1) * t1);  // re-orthogonalise against rounding
}

glm::dvec3 rotate_about(const glm::dvec3& v, const glm::dvec3& axis, double angle) {
  return v * std::cos(angle) + glm::cross(axis, v) * std::sin(angle);  // v is perpendicular to axis
}

// Rotation-minimising frames along the curve. For a loop, transport does not in general return
// to the starting normal (the frame's holonomy); the mismatch angle is spread evenly along the
// arc length so that the last ring joins the first without a seam.
Frames transport_frames(const TubeSpec& spec) {
  const auto& c = spec.centre;
  Frames f{tangents(c, spec.closed_loop), {}};
  f.normal.resize(c.size());
  f.normal[0] = perpendicular(f.tangent[0]);
  for (std::size_t i = 1; i < c.size(); ++i)
    f.normal[i] = transport(c[i - 1], f.tangent[i - 1], f.normal[i - 1], c[i], f.tangent[i]);
  if (!spec.closed_loop) return f;
  const glm::dvec3 back = transport(c.back(), f.tangent.back(), f.normal.back(), c[0], f.tangent[0]);
  const double mismatch =
      std::atan2(glm::dot(glm::cross(back, f.normal[0]), f.tangent[0]), glm::dot(back, f.normal[0]));
  std::vector<double> arc(c.size() + 1, 0.0);
  for (std::size_t i = 0; i < c.size(); ++i) arc[i + 1] = arc[i] + glm::length(c[(i + 1) % c.size()] - c[i]);
  for (std::size_t i = 0; i < c.size(); ++i)
    f.normal[i] = rotate_about(f.normal[i], f.tangent[i], mismatch * arc[i] / arc.back());
  return f;
}

// Quads between consecutive rings, split into two triangles counter-clockwise from outside.
void ring_quads(Mesh& m, uint32_t ring_a, uint32_t ring_b, int sides) {
  for (int k = 0; k < sides; ++k) {
    const uint32_t k1 = static_cast<uint32_t>((k + 1) % sides);
    const uint32_t a = ring_a + k, b = ring_a + k1, c = ring_b + k1, d = ring_b + k;
    m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
  }
}

// A flat cap fanned over a ring without a centre vertex; `facing_forward` is true at the end
// of the curve, where the outside lies along the tangent.
void ring_cap(Mesh& m, uint32_t ring, int sides, bool facing_forward) {
  for (int k = 1; k + 1 < sides; ++k) {
    const uint32_t b = ring + k, c = ring + k + 1;
    if (facing_forward)
      m.indices.insert(m.indices.end(), {ring, b, c});
    else
      m.indices.insert(m.indices.end(), {ring, c, b});
  }
}

}  // namespace

Mesh sweep_tube(const TubeSpec& spec) {
  const Frames f = transport_frames(spec);
  const int sides = spec.sides;
  Mesh m;
  for (std::size_t i = 0; i < spec.centre.size(); ++i) {
    const glm::dvec3 binormal = glm::cross(f.tangent[i], f.normal[i]);
    for (int k = 0; k < sides; ++k) {
      // Angle increases from normal towards binormal: right-handed about the tangent.
      const double a = 2.0 * std::numbers::pi * k / sides;
      const glm::dvec3 dir = std::cos(a) * f.normal[i] + std::sin(a) * binormal;
      m.positions.push_back(glm::vec3(spec.centre[i] + spec.radius * dir));
      m.normals.push_back(glm::vec3(dir));
    }
  }
  const auto rings = static_cast<uint32_t>(spec.centre.size());
  for (uint32_t i = 0; i + 1 < rings; ++i) ring_quads(m, i * sides, (i + 1) * sides, sides);
  if (spec.closed_loop) {
    ring_quads(m, (rings - 1) * sides, 0, sides);
  } else {
    ring_cap(m, 0, sides, false);
    ring_cap(m, (rings - 1) * sides, sides, true);
  }
  return m;
}

namespace {

// The vertices of one profile point: a ring, or a single pole on the axis. Returns its first index.
uint32_t revolve_point(Mesh& m, const glm::dvec2& ry, const glm::dvec2& n, int segments) {
  const auto first = static_cast<uint32_t>(m.positions.size());
  const int count = ry.x == 0.0 ? 1 : segments;
  for (int k = 0; k < count; ++k) {
    const double a = 2.0 * std::numbers::pi * k / segments;
    m.positions.push_back(glm::vec3(ry.x * std::cos(a), ry.y, ry.x * std::sin(a)));
    m.normals.push_back(glm::vec3(glm::normalize(glm::dvec3(n.x * std::cos(a), n.y, n.x * std::sin(a)))));
  }
  return first;
}

// The band between two profile points (ring-ring quads, or a fan to a pole), wound so that the
// geometric normal agrees with the declared one.
void revolve_band(Mesh& m, uint32_t a, bool a_pole, uint32_t b, bool b_pole, int segments) {
  const std::size_t begin = m.indices.size();
  for (int k = 0; k < segments; ++k) {
    const auto k1 = static_cast<uint32_t>((k + 1) % segments);
    const uint32_t a0 = a_pole ? a : a + k, a1 = a_pole ? a : a + k1;
    const uint32_t b0 = b_pole ? b : b + k, b1 = b_pole ? b : b + k1;
    if (!a_pole) m.indices.insert(m.indices.end(), {a0, a1, b1});
    if (!b_pole) m.indices.insert(m.indices.end(), {a0, b1, b0});
  }
  // Test the band's first triangle against the declared normal of its first corner.
  const glm::vec3 p0 = m.positions[m.indices[begin]], p1 = m.positions[m.indices[begin + 1]],
                  p2 = m.positions[m.indices[begin + 2]];
  if (glm::dot(glm::cross(p1 - p0, p2 - p0), m.normals[m.indices[begin]]) < 0.0f)
    for (std::size_t t = begin; t < m.indices.size(); t += 3) std::swap(m.indices[t + 1], m.indices[t + 2]);
}

}  // namespace

Mesh revolve_profile(const std::vector<ProfilePiece>& pieces, int segments) {
  Mesh m;
  for (const ProfilePiece& piece : pieces) {
    uint32_t prev = 0;
    for (std::size_t i = 0; i < piece.points.size(); ++i) {
      const uint32_t cur = revolve_point(m, piece.points[i], piece.normal, segments);
      if (i > 0) revolve_band(m, prev, piece.points[i - 1].x == 0.0, cur, piece.points[i].x == 0.0, segments);
      prev = cur;
    }
  }
  return m;
}

}  // namespace pv::mesh_detail
