#include "mesh_cache.h"

#include <sstream>

#include "batch/renderer_slot.h"
#include "render/scene_renderer.h"

namespace pv::python {

std::string mesh_key(const Scene& scene) {
  std::ostringstream s;
  bool adaptive = false;
  for (const MeshItem& m : scene.meshes) {
    s << "mesh " << m.file << '|' << m.procedural << ' ' << m.subdivide << ' ' << m.adaptive_tolerance << '/'
      << m.adaptive_max_levels << '\n';
    adaptive = adaptive || m.adaptive_tolerance > 0.0f;
  }
  for (const ExploratoryCamera& c : scene.cameras)
    s << "painted " << c.painted.enabled << ' ' << c.painted.attribute << '|' << c.painted.file << '\n';
  s << input_file_stamps(scene);
  if (adaptive) s << scene.hash;  // adaptive subdivision follows the camera and the transforms
  return s.str();
}

std::vector<Mesh> MeshCache::meshes_for(const Scene& scene) {
  const std::string key = mesh_key(scene);
  std::lock_guard lock(mutex_);
  if (key != key_ || meshes_.empty()) {
    key_.clear();
    meshes_ = load_scene_meshes(scene);
    key_ = key;
    ++loads_;
  }
  return meshes_;
}

}  // namespace pv::python
