// polyview mesh: first-hit ray casting against world-space triangles, through a BVH built once
// (Embree 3 inside; no Embree type appears here). The keyframe panorama's ROI centers use it.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <span>

#include <glm/glm.hpp>

namespace pv {

// The first surface a ray meets, or a miss (hit false, triangle -1, the rest zero).
struct RayHit {
  bool hit = false;
  float distance = 0.0f;        // world units from the ray's origin along its unit direction
  glm::vec3 point{0.0f};        // world: origin + distance * normalize(direction)
  int triangle = -1;            // index of the triangle (indices[3 t .. 3 t + 2]); -1 = miss
  glm::vec2 barycentric{0.0f};  // (u, v): point = (1 - u - v) p0 + u p1 + v p2 of that triangle
};

// How much time the BVH build spends for faster rays (Embree's build qualities). Low is a quick
// Morton build: the choice when only a few rays are cast, as for the panorama's ROI centers.
enum class BvhQuality { Low, Medium, High };

// A BVH over world-space triangles, built in the constructor; the inputs are copied, so they need
// not outlive it. Degenerate triangles are allowed (they are never hit). first_hit() is const
// and may be called from several threads at once. Move-only.
class RayCaster {
 public:
  // positions: world; indices: three per triangle (all meshes concatenated, offsets applied).
  // Throws std::invalid_argument for an index >= positions.size() or an index count that is not
  // a multiple of 3, RuntimeFailure when Embree fails (no device, out of memory).
  RayCaster(std::span<const glm::vec3> positions, std::span<const uint32_t> indices,
            BvhQuality quality = BvhQuality::Low);
  ~RayCaster();
  RayCaster(RayCaster&&) noexcept;
  RayCaster& operator=(RayCaster&&) noexcept;
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // The nearest hit with distance in [t_min, t_max] (world units along the unit direction; both
  // faces of a triangle count). direction need not be unit length; a zero or non-finite
  // direction or origin throws std::invalid_argument.
  RayHit first_hit(glm::vec3 origin, glm::vec3 direction, float t_min = 0.0f,
                   float t_max = std::numeric_limits<float>::infinity()) const;

  size_t triangle_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pv
