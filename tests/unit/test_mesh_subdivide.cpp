// Uniform subdivision: Euler's counts, original vertices untouched and first, midpoints exact,
// and the polyhedron itself unchanged (same volume, still closed).
#include <gtest/gtest.h>

#include "mesh/mesh.h"
#include "mesh_measures.h"

namespace pv {
namespace {

TEST(Subdivide, CountsFollowEuler) {
  const Mesh sphere = make_sphere(16, 8);
  const size_t v = sphere.positions.size(), f = sphere.indices.size() / 3, e = 3 * f / 2;  // closed
  ASSERT_EQ(v - e + f, 2u);
  const Mesh once = subdivide_uniform(sphere, 1);
  EXPECT_EQ(once.positions.size(), v + e);
  EXPECT_EQ(once.indices.size() / 3, 4 * f);
  const Mesh twice = subdivide_uniform(sphere, 2);
  EXPECT_EQ(twice.indices.size() / 3, 16 * f);
  EXPECT_EQ(twice.positions.size() - (twice.indices.size() / 3 * 3 / 2) + twice.indices.size() / 3, 2u);
  EXPECT_EQ(subdivide_uniform(sphere, 0).positions, sphere.positions);
}

TEST(Subdivide, KeepsTheOriginalVerticesAndAddsExactMidpoints) {
  const Mesh sphere = make_sphere(16, 8);
  const Mesh once = subdivide_uniform(sphere, 1);
  for (size_t i = 0; i < sphere.positions.size(); ++i) EXPECT_EQ(once.positions[i], sphere.positions[i]);
  // The first triangle (a, b, c) becomes (a, ab, ca) first: ab is the midpoint of a and b.
  const uint32_t a = sphere.indices[0], b = sphere.indices[1], c = sphere.indices[2];
  EXPECT_EQ(once.indices[0], a);
  const glm::vec3 ab = once.positions[once.indices[1]], ca = once.positions[once.indices[2]];
  EXPECT_EQ(ab, 0.5f * (sphere.positions[a] + sphere.positions[b]));
  EXPECT_EQ(ca, 0.5f * (sphere.positions[c] + sphere.positions[a]));
  for (const glm::vec3& n : once.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
}

TEST(Subdivide, LeavesThePolyhedronUnchanged) {
  const Mesh sphere = make_sphere(24, 12);
  const double volume = test::signed_volume(sphere);
  EXPECT_NEAR(test::signed_volume(subdivide_uniform(sphere, 2)), volume, 1e-5 * volume);
}

TEST(Subdivide, InterpolatesScalarsAtMidpoints) {
  Mesh sphere = make_sphere(16, 8);
  VertexScalar s{"paint", {}};
  for (size_t v = 0; v < sphere.positions.size(); ++v) s.values.push_back(static_cast<float>(v % 7));
  sphere.scalars.push_back(s);
  const Mesh once = subdivide_uniform(sphere, 1);
  ASSERT_EQ(once.scalars.size(), 1u);
  EXPECT_EQ(once.scalars[0].name, "paint");
  ASSERT_EQ(once.scalars[0].values.size(), once.positions.size());
  for (size_t v = 0; v < sphere.positions.size(); ++v) EXPECT_EQ(once.scalars[0].values[v], s.values[v]);
  // In (a, ab, ca), the first child of the first triangle, ab and ca carry the means of their ends.
  const uint32_t a = sphere.indices[0], b = sphere.indices[1], c = sphere.indices[2];
  EXPECT_EQ(once.scalars[0].values[once.indices[1]], 0.5f * (s.values[a] + s.values[b]));
  EXPECT_EQ(once.scalars[0].values[once.indices[2]], 0.5f * (s.values[c] + s.values[a]));
}

}  // namespace
}  // namespace pv
