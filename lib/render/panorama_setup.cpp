#include "render/panorama_setup.h"

#include <cstdio>

#include "render/scene_camera.h"

namespace pv {
namespace {

std::vector<PvCamera> keyframe_cameras(const Scene& scene) {
  std::vector<PvCamera> out;
  for (const LinearCamera& k : scene.panorama.keyframes) out.push_back(make_gpu_camera(k, scene_aspect(scene)));
  return out;
}

PanoramaOptions panorama_options(const Scene& scene) {
  PanoramaOptions o;
  o.occlusion = scene.panorama.occlusion;
  o.blend = scene.panorama.paper_blend ? PanoramaBlend::Paper : PanoramaBlend::Continuous;
  if (scene.panorama.r_out > 0.0f) o.r_out = scene.panorama.r_out;
  if (scene.panorama.r_in > 0.0f) o.r_in = scene.panorama.r_in;
  o.destinations = scene.panorama.destinations;
  o.file = scene.file;
  return o;
}

std::string report_json(const PanoramaSetup& s, const KeyframePanorama& k) {
  std::string out = "{\"centers\": [";
  char text[128];
  for (size_t i = 0; i < s.clusters.centers.size(); ++i) {
    const glm::vec3 c = s.clusters.centers[i];
    std::snprintf(text, sizeof(text), "%s[%.6g, %.6g, %.6g]", i ? ", " : "", c.x, c.y, c.z);
    out += text;
  }
  out += "], \"destinations\": [";
  for (size_t i = 0; i < k.view.destinations.size(); ++i) {
    std::snprintf(text, sizeof(text), "%s[%.6g, %.6g]", i ? ", " : "", k.view.destinations[i].x,
                  k.view.destinations[i].y);
    out += text;
  }
  return out + "], \"occlusion_switched\": " + std::to_string(s.clusters.switched) + "}";
}

}  // namespace

PvSingh panorama_program_setup(const Scene& scene) {
  PvSingh s{};
  const std::vector<PvCamera> cameras = keyframe_cameras(scene);
  for (size_t i = 0; i < cameras.size(); ++i) {
    s.cameras[i] = cameras[i];
    s.rotations[i] = camera_rotation(cameras[i]);
    s.influences[i].painted = glm::vec4(1.0f, 0.0f, 0.0f, 1.0f);  // the weight is the painted value
  }
  s.setup = glm::ivec4(static_cast<int>(cameras.size()), 0, 1, 0);  // eq. 5c: a blend of points
  return s;
}

PanoramaSetup panorama_setup(const Scene& scene, const std::vector<Mesh>& meshes) {
  // Every mesh in world space, concatenated: the clustering is over the whole model.
  std::vector<glm::vec3> positions, normals;
  std::vector<uint32_t> indices;
  for (size_t m = 0; m < meshes.size(); ++m) {
    const glm::mat4& model = scene.meshes[m].transform;
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(model)));
    const uint32_t offset = static_cast<uint32_t>(positions.size());
    for (size_t v = 0; v < meshes[m].positions.size(); ++v) {
      positions.push_back(glm::vec3(model * glm::vec4(meshes[m].positions[v], 1.0f)));
      normals.push_back(glm::normalize(normal_matrix * meshes[m].normals[v]));
    }
    for (uint32_t i : meshes[m].indices) indices.push_back(i + offset);
  }
  const RayCaster caster(positions, indices);
  const std::vector<PvCamera> keyframes = keyframe_cameras(scene);
  const PanoramaOptions options = panorama_options(scene);
  PanoramaSetup s;
  s.clusters = cluster_keyframes(keyframes, positions, normals, caster, options);
  const KeyframePanorama k = make_keyframe_panorama(keyframes, s.clusters, positions, options);
  s.singh = panorama_program_setup(scene);
  for (size_t i = 0; i < k.view.cameras.size(); ++i) {
    s.singh.cameras[i] = k.view.cameras[i];
    s.singh.rotations[i] = camera_rotation(k.view.cameras[i]);
  }
  s.average_camera = k.view.average_camera;
  s.singh.viewer_rotation = camera_rotation(s.average_camera);  // the frame's camera (scene_projection.cpp)
  size_t offset = 0;
  for (const Mesh& mesh : meshes) {
    s.weights.emplace_back(k.weights.begin() + static_cast<std::ptrdiff_t>(offset),
                           k.weights.begin() + static_cast<std::ptrdiff_t>(offset + mesh.positions.size()));
    offset += mesh.positions.size();
  }
  s.report = report_json(s, k);
  return s;
}

}  // namespace pv
