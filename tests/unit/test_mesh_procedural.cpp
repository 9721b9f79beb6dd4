// Tests of the procedural meshes: counts (the widgets paper's helix and mug), closed surfaces
// wound counter-clockwise from outside, unit normals, fit in [-1, 1]^3, determinism.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include "mesh/mesh.h"
#include "mesh_measures.h"

namespace {

using pv::test::signed_volume;

// Closed and consistently wound: after merging vertices at equal positions (the box and the
// cup repeat corners for sharp normals), every directed edge occurs once and its reverse once.
void expect_closed_and_consistent(const pv::Mesh& m) {
  std::map<std::array<float, 3>, uint32_t> weld;
  std::vector<uint32_t> id(m.positions.size());
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const std::array<float, 3> key{m.positions[v].x, m.positions[v].y, m.positions[v].z};
    id[v] = weld.emplace(key, static_cast<uint32_t>(weld.size())).first->second;
  }
  std::map<std::pair<uint32_t, uint32_t>, int> edges;
  for (std::size_t t = 0; t < m.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = id[m.indices[t + k]], b = id[m.indices[t + (k + 1) % 3]];
      ASSERT_NE(a, b) << "degenerate triangle " << t / 3;
      ++edges[{a, b}];
    }
  int bad = 0;
  for (const auto& [e, count] : edges)
    if (count != 1 || edges.count({e.second, e.first}) == 0 || edges.at({e.second, e.first}) != 1) ++bad;
  EXPECT_EQ(bad, 0) << "edges that are open, repeated or wound the same way on both sides";
}

void expect_unit_normals(const pv::Mesh& m) {
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (const glm::vec3& n : m.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f);
}

// Vertex normals agree with the faces they belong to (never pointing inward).
void expect_normals_follow_faces(const pv::Mesh& m, float min_dot) {
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    const glm::vec3 face = glm::normalize(glm::cross(b - a, c - a));
    for (int k = 0; k < 3; ++k) ASSERT_GE(glm::dot(face, m.normals[m.indices[t + k]]), min_dot) << "triangle " << t / 3;
  }
}

void expect_in_unit_cube(const pv::Mesh& m) {
  const pv::Bounds b = pv::mesh_bounds(m);
  for (int c = 0; c < 3; ++c) {
    EXPECT_GE(b.min[c], -1.0f - 1e-6f);
    EXPECT_LE(b.max[c], 1.0f + 1e-6f);
    EXPECT_NEAR(b.min[c] + b.max[c], 0.0f, 2e-3f) << "not centred on axis " << c;
  }
}

void expect_identical(const pv::Mesh& a, const pv::Mesh& b) {
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.indices, b.indices);
}

}  // namespace

TEST(Procedural, SphereIsAClosedOutwardUnitSphere) {
  const pv::Mesh m = pv::make_sphere(64, 32);
  EXPECT_EQ(m.positions.size(), 2u + 31u * 64u);
  EXPECT_EQ(m.indices.size() / 3, 2u * 64u * 31u);
  expect_unit_normals(m);
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    EXPECT_NEAR(glm::length(m.positions[v]), 1.0f, 1e-6f);
    EXPECT_EQ(m.normals[v], m.positions[v]);
  }
  expect_closed_and_consistent(m);
  EXPECT_NEAR(signed_volume(m), 4.0 / 3.0 * std::numbers::pi, 0.02);  // positive: outward
  expect_normals_follow_faces(m, 0.9f);
  expect_in_unit_cube(m);
  expect_identical(m, pv::make_sphere(64, 32));
  // Tiny arguments are clamped to a closed solid.
  const pv::Mesh tiny = pv::make_sphere(1, 1);
  expect_closed_and_consistent(tiny);
  EXPECT_GT(signed_volume(tiny), 0.0);
}

TEST(Procedural, ComputedNormalsOnTheSphereAreOutward) {
  pv::Mesh m = pv::make_sphere(48, 24);
  pv::compute_normals(m);
  expect_unit_normals(m);
  for (std::size_t v = 0; v < m.positions.size(); ++v)
    EXPECT_GT(glm::dot(m.normals[v], m.positions[v]), 0.995f) << "vertex " << v;  // close to radial
}

TEST(Procedural, BoxIsTheCubeWithFlatNormals) {
  pv::Mesh m = pv::make_box();
  EXPECT_EQ(m.positions.size(), 24u);
  EXPECT_EQ(m.indices.size() / 3, 12u);
  const pv::Bounds b = pv::mesh_bounds(m);
  EXPECT_EQ(b.min, glm::vec3(-1.0f));
  EXPECT_EQ(b.max, glm::vec3(1.0f));
  expect_unit_normals(m);
  expect_closed_and_consistent(m);
  EXPECT_NEAR(signed_volume(m), 8.0, 1e-6);
  expect_normals_follow_faces(m, 1.0f - 1e-6f);  // flat: each vertex normal is its face's
  // Computed normals reproduce the flat ones: each face has its own four vertices.
  const std::vector<glm::vec3> flat = m.normals;
  pv::compute_normals(m);
  for (std::size_t v = 0; v < flat.size(); ++v) EXPECT_EQ(m.normals[v], flat[v]);
}

TEST(Procedural, HelixMatchesThePaper) {
  const pv::Mesh m = pv::make_helix();
  // The paper: 13,248 vertices, 27,689 faces. Ours: 552 rings of 24 = 13,248 vertices and
  // 26,492 triangles (a closed triangle mesh cannot have the paper's odd face count).
  EXPECT_EQ(m.positions.size(), 13248u);
  EXPECT_EQ(m.indices.size() / 3, 26492u);
  EXPECT_NEAR(static_cast<double>(m.indices.size() / 3), 27689.0, 0.05 * 27689.0);
  expect_unit_normals(m);
  expect_closed_and_consistent(m);
  // Tube volume: pi r^2 times the centre line's length (5.5 turns of radius 0.75 rising 1.76).
  const double length = 5.5 * std::hypot(2.0 * std::numbers::pi * 0.75, 1.76 / 5.5);
  EXPECT_NEAR(signed_volume(m), std::numbers::pi * 0.12 * 0.12 * length, 0.03 * signed_volume(m));
  expect_normals_follow_faces(m, -1e-3f);  // radial normals; at the caps they lie in the cap's plane
  expect_in_unit_cube(m);
  const pv::Bounds b = pv::mesh_bounds(m);
  EXPECT_NEAR(b.max.y - b.min.y, 2.0f, 2e-3f);  // height 2
  // Winds round the y axis: the tube never comes near the axis.
  for (const glm::vec3& p : m.positions) ASSERT_GT(std::hypot(p.x, p.z), 0.6f);
  expect_identical(m, pv::make_helix());
}

TEST(Procedural, KnottedMugMatchesThePaper) {
  const pv::Mesh m = pv::make_knotted_mug();
  // The paper: about 5,382 vertices. Ours: cup 64 * 24 + 2, knot 16 * 151, handle 12 * 119.
  EXPECT_EQ(m.positions.size(), 5382u);
  EXPECT_EQ(m.indices.size() / 3, 10244u);
  expect_unit_normals(m);
  expect_closed_and_consistent(m);  // cup, knot and handle are each closed
  EXPECT_GT(signed_volume(m), 0.0);
  expect_normals_follow_faces(m, -1e-3f);
  expect_in_unit_cube(m);
  const pv::Bounds b = pv::mesh_bounds(m);
  EXPECT_NEAR(std::max({b.max.x, b.max.y, b.max.z}), 1.0f, 1e-6f);  // fills the unit cube along its longest side
  expect_identical(m, pv::make_knotted_mug());
}
