// The ray caster (lib/mesh/ray_caster.h, Embree inside): known hits on the box and the sphere,
// misses, the distance window, and agreement with a brute-force ray-triangle test.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "mesh/mesh.h"
#include "mesh/ray_caster.h"

namespace pv {
namespace {

RayCaster caster_of(const Mesh& m) { return RayCaster(m.positions, m.indices); }

// Moller-Trumbore, both faces; the smallest t >= t_min, or infinity.
float brute_force_distance(const Mesh& m, glm::vec3 o, glm::vec3 d, float t_min) {
  float best = std::numeric_limits<float>::infinity();
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    const glm::vec3 e1 = b - a, e2 = c - a, p = glm::cross(d, e2);
    const float det = glm::dot(e1, p);
    if (std::abs(det) < 1e-12f) continue;
    const glm::vec3 s = o - a;
    const float u = glm::dot(s, p) / det;
    const glm::vec3 q = glm::cross(s, e1);
    const float v = glm::dot(d, q) / det;
    const float dist = glm::dot(e2, q) / det;
    if (u >= 0 && v >= 0 && u + v <= 1 && dist >= t_min && dist < best) best = dist;
  }
  return best;
}

TEST(RayCaster, BoxHitsAtKnownDistances) {
  const Mesh box = make_box();  // [-1, 1]^3
  const RayCaster rc = caster_of(box);
  EXPECT_EQ(rc.triangle_count(), box.indices.size() / 3);

  const RayHit front = rc.first_hit({0.25f, -0.5f, 5.0f}, {0, 0, -1});
  ASSERT_TRUE(front.hit);
  EXPECT_NEAR(front.distance, 4.0f, 1e-5f);
  EXPECT_NEAR(front.point.z, 1.0f, 1e-5f);
  EXPECT_NEAR(front.point.x, 0.25f, 1e-5f);
  ASSERT_GE(front.triangle, 0);
  for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(box.positions[box.indices[3 * front.triangle + k]].z, 1.0f);
  // The barycentric coordinates rebuild the point from the triangle's corners.
  const glm::vec3 p0 = box.positions[box.indices[3 * front.triangle]];
  const glm::vec3 p1 = box.positions[box.indices[3 * front.triangle + 1]];
  const glm::vec3 p2 = box.positions[box.indices[3 * front.triangle + 2]];
  const glm::vec2 uv = front.barycentric;
  const glm::vec3 rebuilt = (1.0f - uv.x - uv.y) * p0 + uv.x * p1 + uv.y * p2;
  EXPECT_NEAR(glm::length(rebuilt - front.point), 0.0f, 1e-5f);

  // The direction need not be unit length: distances are world units.
  const RayHit scaled = rc.first_hit({0.0f, 0.0f, 5.0f}, {0, 0, -3});
  ASSERT_TRUE(scaled.hit);
  EXPECT_NEAR(scaled.distance, 4.0f, 1e-5f);
  // Oblique: meets the +x face at (1, 0.5, -0.25) after 3 units along x.
  const RayHit oblique = rc.first_hit({4.0f, 0.5f, 0.5f}, {-1, 0, -0.25f});
  ASSERT_TRUE(oblique.hit);
  EXPECT_NEAR(oblique.distance, 3.0f * std::sqrt(1.0625f), 1e-4f);
  EXPECT_NEAR(oblique.point.z, -0.25f, 1e-5f);
  // Rays through the face's center and along both diagonals (one of them the edge its two
  // triangles share) still hit.
  for (const glm::vec3 o :
       {glm::vec3(0, 0, 5), glm::vec3(0.5f, 0.5f, 5), glm::vec3(0.5f, -0.5f, 5), glm::vec3(-0.9f, 0.9f, 5)}) {
    const RayHit shared = rc.first_hit(o, {0, 0, -1});
    ASSERT_TRUE(shared.hit) << o.x << " " << o.y;
    EXPECT_NEAR(shared.distance, 4.0f, 1e-5f);
  }
  // From inside, back faces count: the +x face at distance 1.
  const RayHit inside = rc.first_hit({0, 0, 0}, {1, 0, 0});
  ASSERT_TRUE(inside.hit);
  EXPECT_NEAR(inside.distance, 1.0f, 1e-5f);
  // t_min skips the front face: the back face at distance 6.
  const RayHit back = rc.first_hit({0, 0, 5}, {0, 0, -1}, 4.5f);
  ASSERT_TRUE(back.hit);
  EXPECT_NEAR(back.distance, 6.0f, 1e-5f);
  EXPECT_NEAR(back.point.z, -1.0f, 1e-5f);
}

TEST(RayCaster, SphereHitNearTheRadius) {
  const Mesh sphere = make_sphere();  // radius 1, 64 x 32
  const RayCaster rc = caster_of(sphere);
  for (const glm::vec3 towards :
       {glm::vec3(0, 0, 1), glm::vec3(0.6f, 0, 0.8f), glm::vec3(0, 1, 0), glm::vec3(-0.48f, 0.6f, -0.64f)}) {
    const glm::vec3 dir = glm::normalize(towards);
    const glm::vec3 eye = 5.0f * dir;
    const RayHit hit = rc.first_hit(eye, -dir);
    ASSERT_TRUE(hit.hit);
    // The tessellation lies inside the unit sphere, its chords sag by at most 1 - cos(pi / 32).
    EXPECT_GE(hit.distance, 4.0f - 1e-5f);
    EXPECT_LE(hit.distance, 4.0f + 0.005f);
    EXPECT_NEAR(glm::length(hit.point - (eye - hit.distance * dir)), 0.0f, 1e-5f);
  }
}

TEST(RayCaster, MissesAreReportedClearly) {
  const RayCaster rc = caster_of(make_sphere());
  for (const RayHit& miss : {rc.first_hit({0, 0, 5}, {0, 1, 0}), rc.first_hit({0, 0, 5}, {0, 0, 1}),
                             rc.first_hit({0, 0, 5}, {0, 0, -1}, 0.0f, 3.9f), rc.first_hit({3, 3, 0}, {0, 0, -1})}) {
    EXPECT_FALSE(miss.hit);
    EXPECT_EQ(miss.triangle, -1);
    EXPECT_EQ(miss.distance, 0.0f);
  }
  // An empty mesh: every ray misses.
  const RayCaster empty({}, {});
  EXPECT_EQ(empty.triangle_count(), 0u);
  EXPECT_FALSE(empty.first_hit({0, 0, 5}, {0, 0, -1}).hit);
}

TEST(RayCaster, AgreesWithBruteForce) {
  const Mesh sphere = make_sphere(16, 8);
  for (BvhQuality q : {BvhQuality::Low, BvhQuality::Medium, BvhQuality::High}) {
    const RayCaster rc(sphere.positions, sphere.indices, q);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    int hits = 0;
    for (int i = 0; i < 300; ++i) {
      const glm::vec3 o(3.0f * u(rng), 3.0f * u(rng), 3.0f * u(rng));
      const glm::vec3 target(0.8f * u(rng), 0.8f * u(rng), 0.8f * u(rng));
      const glm::vec3 d = glm::normalize(target - o + glm::vec3(0.7f * u(rng), 0.7f * u(rng), 0.0f));
      const float expected = brute_force_distance(sphere, o, d, 0.0f);
      const RayHit hit = rc.first_hit(o, d);
      ASSERT_EQ(hit.hit, std::isfinite(expected)) << "ray " << i;
      if (hit.hit) {
        ++hits;
        EXPECT_NEAR(hit.distance, expected, 1e-4f) << "ray " << i;
      }
    }
    EXPECT_GT(hits, 50);
    EXPECT_LT(hits, 300);
  }
}

TEST(RayCaster, BadInputThrows) {
  const Mesh box = make_box();
  std::vector<uint32_t> bad = box.indices;
  bad[5] = static_cast<uint32_t>(box.positions.size());
  EXPECT_THROW(RayCaster(box.positions, bad), std::invalid_argument);
  bad.pop_back();
  EXPECT_THROW(RayCaster(box.positions, bad), std::invalid_argument);
  const RayCaster rc = caster_of(box);
  EXPECT_THROW(rc.first_hit({0, 0, 5}, {0, 0, 0}), std::invalid_argument);
  EXPECT_THROW(rc.first_hit({0, 0, NAN}, {0, 0, -1}), std::invalid_argument);
}

}  // namespace
}  // namespace pv
