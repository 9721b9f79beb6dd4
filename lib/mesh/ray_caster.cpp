// First-hit ray casting with Embree 3: one device and one scene of one triangle geometry per
// RayCaster, the buffers copied into Embree's own (padded) storage.
#include "mesh/ray_caster.h"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include <embree3/rtcore.h>

#include "core/error.h"

namespace pv {
namespace {

RTCBuildQuality embree_quality(BvhQuality quality) {
  switch (quality) {
    case BvhQuality::Low:
      return RTC_BUILD_QUALITY_LOW;
    case BvhQuality::Medium:
      return RTC_BUILD_QUALITY_MEDIUM;
    case BvhQuality::High:
      return RTC_BUILD_QUALITY_HIGH;
  }
  return RTC_BUILD_QUALITY_MEDIUM;
}

void check_device(RTCDevice device, const char* step) {
  const RTCError e = rtcGetDeviceError(device);
  if (e != RTC_ERROR_NONE)
    throw RuntimeFailure(std::string("ray caster: Embree failed to ") + step + " (RTCError " +
                         std::to_string(static_cast<int>(e)) + ")");
}

bool finite3(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// One triangle geometry in Embree's own buffers (padded so that the last element can be read
// with one SSE load; shared buffers would need that padding from the caller).
void attach_triangles(RTCDevice device, RTCScene scene, std::span<const glm::vec3> positions,
                      std::span<const uint32_t> indices, RTCBuildQuality quality) {
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetGeometryBuildQuality(geometry, quality);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               3 * sizeof(float), positions.size()));
  auto* triangles = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(uint32_t), indices.size() / 3));
  if (!vertices || !triangles) {
    rtcReleaseGeometry(geometry);
    check_device(device, "allocate the mesh buffers");
    throw RuntimeFailure("ray caster: Embree failed to allocate the mesh buffers");
  }
  for (size_t i = 0; i < positions.size(); ++i) std::memcpy(vertices + 3 * i, &positions[i], 3 * sizeof(float));
  std::memcpy(triangles, indices.data(), indices.size() * sizeof(uint32_t));
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene, geometry);
  rtcReleaseGeometry(geometry);
}

}  // namespace

struct RayCaster::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  size_t triangles = 0;
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

RayCaster::RayCaster(std::span<const glm::vec3> positions, std::span<const uint32_t> indices, BvhQuality quality)
    : impl_(std::make_unique<Impl>()) {
  if (indices.size() % 3 != 0)
    throw std::invalid_argument("RayCaster: index count " + std::to_string(indices.size()) + " is not a multiple of 3");
  for (size_t i = 0; i < indices.size(); ++i)
    if (indices[i] >= positions.size())
      throw std::invalid_argument("RayCaster: index " + std::to_string(i) + " (" + std::to_string(indices[i]) +
                                  ") is not below the vertex count " + std::to_string(positions.size()));
  impl_->triangles = indices.size() / 3;
  impl_->device = rtcNewDevice(nullptr);
  if (!impl_->device) {
    check_device(nullptr, "create a device");
    throw RuntimeFailure("ray caster: Embree failed to create a device");
  }
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneBuildQuality(impl_->scene, embree_quality(quality));
  // Robust mode: a ray through a shared edge or vertex (a keyframe aimed at a box face's center
  // meets its diagonal) hits one of the triangles instead of slipping between them.
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  if (impl_->triangles > 0) attach_triangles(impl_->device, impl_->scene, positions, indices, embree_quality(quality));
  rtcCommitScene(impl_->scene);
  check_device(impl_->device, "build the BVH");
}

RayCaster::~RayCaster() = default;
RayCaster::RayCaster(RayCaster&&) noexcept = default;
RayCaster& RayCaster::operator=(RayCaster&&) noexcept = default;

size_t RayCaster::triangle_count() const { return impl_->triangles; }

RayHit RayCaster::first_hit(glm::vec3 origin, glm::vec3 direction, float t_min, float t_max) const {
  const float length = glm::length(direction);
  if (!finite3(origin) || !finite3(direction) || !(length > 0.0f) || !std::isfinite(length))
    throw std::invalid_argument(
        "RayCaster::first_hit: the origin must be finite and the direction finite and non-zero");
  const glm::vec3 d = direction / length;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = origin.x;
  rh.ray.org_y = origin.y;
  rh.ray.org_z = origin.z;
  rh.ray.dir_x = d.x;
  rh.ray.dir_y = d.y;
  rh.ray.dir_z = d.z;
  rh.ray.tnear = t_min;
  rh.ray.tfar = t_max;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &rh);
  RayHit out;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return out;
  out.hit = true;
  out.distance = rh.ray.tfar;
  out.point = origin + rh.ray.tfar * d;
  out.triangle = static_cast<int>(rh.hit.primID);
  out.barycentric = {rh.hit.u, rh.hit.v};
  return out;
}

}  // namespace pv
