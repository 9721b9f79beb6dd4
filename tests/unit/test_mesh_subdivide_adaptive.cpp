// Adaptive subdivision: nothing split under an affine projection, the chord error within
// tolerance under a fisheye, closed meshes stay closed and consistently wound, the triangle
// budget holds, and scalars and normals are interpolated.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

#include "mesh/mesh.h"
#include "mesh_measures.h"

namespace pv {
namespace {

using ToPixels = std::function<glm::vec2(const glm::vec3&)>;

// An equidistant fisheye at the origin looking down -z: radius in pixels = f * (angle off the
// axis). Far from affine: the chords of a mesh a few units away bend by tens of pixels.
glm::vec2 fisheye(const glm::vec3& p) {
  const float f = 600.0f, r = std::hypot(p.x, p.y), theta = std::atan2(r, -p.z);
  const glm::vec2 dir = r > 0.0f ? glm::vec2(p.x, p.y) / r : glm::vec2(0.0f);
  return glm::vec2(960.0f, 540.0f) + f * theta * dir;
}

Mesh moved(Mesh m, const glm::vec3& by) {
  for (glm::vec3& p : m.positions) p += by;
  return m;
}

// Closed meshes near the fisheye: the box's front face at z = -2 straddles the axis, and its
// edge from (-0.5, 0, -2) to (0.5, 0, -2) has no chord error at its midpoint (by symmetry)
// though its quarter points have: bisecting its neighbours alone makes slivers whose error
// never shrinks, which the longest-edge closure prevents.
Mesh near_box() { return moved(make_box(), {0.5f, 0, -3}); }
Mesh near_sphere() { return moved(make_sphere(16, 8), {0, 0.3f, -1.6f}); }

// The largest distance between an edge's projected midpoint and the midpoint of its projected ends.
float max_chord_error(const Mesh& m, const ToPixels& to_pixels) {
  float worst = 0.0f;
  for (size_t t = 0; t < m.indices.size(); t += 3)
    for (size_t k = 0; k < 3; ++k) {
      const glm::vec3 a = m.positions[m.indices[t + k]], b = m.positions[m.indices[t + (k + 1) % 3]];
      worst = std::max(worst, glm::length(to_pixels(0.5f * (a + b)) - 0.5f * (to_pixels(a) + to_pixels(b))));
    }
  return worst;
}

// Closed and consistently wound once vertices at equal positions are merged (make_box repeats
// its corners per face): every directed edge once and its reverse once, so no crack or
// T-junction; returns the Euler characteristic V - E + F.
int expect_closed_and_wound(const Mesh& m) {
  std::map<std::tuple<float, float, float>, uint32_t> ids;
  std::vector<uint32_t> weld(m.positions.size());
  for (size_t v = 0; v < m.positions.size(); ++v)
    weld[v] = ids.try_emplace({m.positions[v].x, m.positions[v].y, m.positions[v].z}, static_cast<uint32_t>(ids.size()))
                  .first->second;
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (size_t t = 0; t < m.indices.size(); t += 3)
    for (size_t k = 0; k < 3; ++k) ++directed[{weld[m.indices[t + k]], weld[m.indices[t + (k + 1) % 3]]}];
  size_t bad = 0;
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    bad += count != 1 || reverse == directed.end() || reverse->second != 1;
  }
  EXPECT_EQ(bad, 0u) << "directed edges without exactly one opposite";
  return static_cast<int>(ids.size()) - static_cast<int>(directed.size() / 2) + static_cast<int>(m.indices.size() / 3);
}

bool same_mesh(const Mesh& a, const Mesh& b) {
  if (a.positions != b.positions || a.normals != b.normals || a.indices != b.indices) return false;
  if (a.scalars.size() != b.scalars.size()) return false;
  for (size_t s = 0; s < a.scalars.size(); ++s)
    if (a.scalars[s].name != b.scalars[s].name || a.scalars[s].values != b.scalars[s].values) return false;
  return true;
}

// A scalar equal to x + 2y at every vertex: linear, so exact midpoints keep it equal to x + 2y.
Mesh with_linear_scalar(Mesh m) {
  VertexScalar s{"paint", {}};
  for (const glm::vec3& p : m.positions) s.values.push_back(p.x + 2.0f * p.y);
  m.scalars.push_back(std::move(s));
  return m;
}

TEST(MeshAdaptiveSubdivide, AffineProjectionSplitsNothing) {
  const Mesh sphere = with_linear_scalar(near_sphere());
  const ToPixels affine = [](const glm::vec3& p) { return glm::vec2(400 * p.x + 30 * p.z + 960, -400 * p.y + 540); };
  EXPECT_TRUE(same_mesh(subdivide_adaptive(sphere, affine, 0.25f, 8, 10'000'000), sphere));
  EXPECT_TRUE(same_mesh(subdivide_adaptive(sphere, fisheye, 0.25f, 0, 10'000'000), sphere));  // no pass
}

TEST(MeshAdaptiveSubdivide, FisheyeChordsEndWithinTolerance) {
  for (const Mesh& base : {near_box(), near_sphere()}) {
    ASSERT_GT(max_chord_error(base, fisheye), 20.0f);  // the test means something
    const Mesh fine = subdivide_adaptive(base, fisheye, 0.5f, 12, 10'000'000);
    EXPECT_LE(max_chord_error(fine, fisheye), 0.5f);
    // Adaptive: fewer triangles than uniform subdivision to the same depth would need.
    EXPECT_LT(fine.indices.size(), subdivide_uniform(base, 4).indices.size());
  }
}

TEST(MeshAdaptiveSubdivide, ClosedMeshesStayClosedAndKeepTheirWinding) {
  for (const Mesh& base : {near_box(), near_sphere()}) {
    ASSERT_EQ(expect_closed_and_wound(base), 2);
    const Mesh fine = subdivide_adaptive(base, fisheye, 0.5f, 6, 10'000'000);
    ASSERT_GT(fine.indices.size(), base.indices.size());
    EXPECT_EQ(expect_closed_and_wound(fine), 2);
    // Children lie in their parents' planes with the parents' winding, so the signed volume
    // (positive for outward faces) is the parent's exactly, up to rounding.
    const double volume = test::signed_volume(base);
    EXPECT_NEAR(test::signed_volume(fine), volume, 1e-5 * volume);
  }
}

TEST(MeshAdaptiveSubdivide, ChildrenFaceTheWayTheirParentsFace) {
  // The box's faces are flat with one normal per face: every child triangle's geometric normal
  // points along the (interpolated, so unchanged) vertex normals of its corners.
  const Mesh fine = subdivide_adaptive(near_box(), fisheye, 0.5f, 6, 10'000'000);
  for (size_t t = 0; t < fine.indices.size(); t += 3) {
    const glm::vec3 a = fine.positions[fine.indices[t]], b = fine.positions[fine.indices[t + 1]],
                    c = fine.positions[fine.indices[t + 2]];
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    for (size_t k = 0; k < 3; ++k)
      ASSERT_GT(glm::dot(n, fine.normals[fine.indices[t + k]]), 0.999f) << "triangle " << t / 3;
  }
}

TEST(MeshAdaptiveSubdivide, TriangleBudgetIsNeverExceeded) {
  const Mesh base = near_sphere();
  const size_t f = base.indices.size() / 3;
  const size_t unlimited = subdivide_adaptive(base, fisheye, 0.5f, 12, 10'000'000).indices.size() / 3;
  for (const size_t budget : {f, f + 1, 2 * f, 3 * f, 10 * f, unlimited - 1}) {
    const Mesh m = subdivide_adaptive(base, fisheye, 0.5f, 12, budget);
    EXPECT_LE(m.indices.size() / 3, budget);
    EXPECT_EQ(expect_closed_and_wound(m), 2) << "budget " << budget;  // whole passes only: still closed
  }
  EXPECT_TRUE(same_mesh(subdivide_adaptive(base, fisheye, 0.5f, 12, f), base));  // the first pass adds triangles
  EXPECT_GT(subdivide_adaptive(base, fisheye, 0.5f, 12, 10 * f).indices.size(), base.indices.size());
}

TEST(MeshAdaptiveSubdivide, InterpolatesScalarsAndNormals) {
  const Mesh base = with_linear_scalar(near_sphere());
  const Mesh fine = subdivide_adaptive(base, fisheye, 0.5f, 6, 10'000'000);
  ASSERT_EQ(fine.scalars.size(), 1u);
  ASSERT_EQ(fine.scalars[0].values.size(), fine.positions.size());
  ASSERT_EQ(fine.normals.size(), fine.positions.size());
  for (size_t v = 0; v < fine.positions.size(); ++v) {
    EXPECT_NEAR(fine.scalars[0].values[v], fine.positions[v].x + 2.0f * fine.positions[v].y, 1e-5f) << "vertex " << v;
    EXPECT_NEAR(glm::length(fine.normals[v]), 1.0f, 1e-5f);
  }
  // The original vertices come first, unchanged.
  for (size_t v = 0; v < base.positions.size(); ++v) EXPECT_EQ(fine.positions[v], base.positions[v]);
}

TEST(MeshAdaptiveSubdivide, EdgesWithoutAFiniteProjectionAreNotSplit) {
  const Mesh base = near_sphere();
  const ToPixels nowhere = [](const glm::vec3&) { return glm::vec2(std::nanf("")); };
  EXPECT_TRUE(same_mesh(subdivide_adaptive(base, nowhere, 0.5f, 6, 10'000'000), base));
  // Points behind z = -1.6 project to infinity: only edges wholly in front of it may split.
  const ToPixels half = [](const glm::vec3& p) {
    return p.z < -1.6f ? fisheye(p) : glm::vec2(std::numeric_limits<float>::infinity());
  };
  const Mesh fine = subdivide_adaptive(base, half, 0.5f, 6, 10'000'000);
  EXPECT_GT(fine.indices.size(), base.indices.size());
  EXPECT_EQ(expect_closed_and_wound(fine), 2);
  for (size_t v = base.positions.size(); v < fine.positions.size(); ++v) EXPECT_LT(fine.positions[v].z, -1.6f);
}

TEST(MeshAdaptiveSubdivide, RejectsABadToleranceOrMesh) {
  const Mesh box = make_box();
  EXPECT_THROW(subdivide_adaptive(box, fisheye, 0.0f, 4, 1000), std::invalid_argument);
  EXPECT_THROW(subdivide_adaptive(box, fisheye, std::nanf(""), 4, 1000), std::invalid_argument);
  Mesh broken = with_linear_scalar(box);
  broken.scalars[0].values.pop_back();
  EXPECT_THROW(subdivide_adaptive(broken, fisheye, 0.5f, 4, 1000), std::invalid_argument);
  EXPECT_THROW(subdivide_uniform(broken, 1), std::invalid_argument);
}

}  // namespace
}  // namespace pv
