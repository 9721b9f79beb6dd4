#include "render/scene_camera.h"

namespace pv {

float scene_aspect(const Scene& scene) {
  return static_cast<float>(scene.output.width) / static_cast<float>(scene.output.height);
}

PvCamera scene_gpu_camera(const Scene& scene) { return make_gpu_camera(scene.camera, scene_aspect(scene)); }

}  // namespace pv
