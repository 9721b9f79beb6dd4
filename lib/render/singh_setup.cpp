#include "render/singh_setup.h"

#include "render/scene_camera.h"

namespace pv {
namespace {

glm::vec4 dropoff_vector(const Dropoff& d) { return {d.intensity, d.radius, d.decay, d.enabled ? 1.0f : 0.0f}; }

}  // namespace

PvSingh singh_uniforms(const Scene& scene) {
  PvSingh s{};
  const float aspect = scene_aspect(scene);
  const int n = static_cast<int>(scene.cameras.size());
  for (int i = 0; i < n; ++i) {
    const ExploratoryCamera& e = scene.cameras[static_cast<size_t>(i)];
    s.cameras[i] = make_gpu_camera(e.camera, aspect, e.viewport);
    s.rotations[i] = camera_rotation(s.cameras[i]);
    s.influences[i].center = glm::vec4(e.camera.center, e.base);
    s.influences[i].positional = dropoff_vector(e.positional);
    s.influences[i].directional = dropoff_vector(e.directional);
    s.influences[i].painted = glm::vec4(e.painted.intensity, 0.0f, 0.0f, e.painted.enabled ? 1.0f : 0.0f);
  }
  s.setup = glm::ivec4(n, scene.master, scene.blend == BlendMode::Points ? 1 : 0, 0);
  s.viewer_rotation = s.rotations[scene.master];
  return s;
}

}  // namespace pv
