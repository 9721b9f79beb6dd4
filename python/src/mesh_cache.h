// polyview Python module: the last scene's meshes, kept across renderers. A Renderer makes a new
// renderer when the structure changes (an output size, a camera count), but the meshes depend
// only on the mesh entries, the painted sources and the files' size and modification time; while
// those stay, the loaded (and subdivided) meshes are reused and only uploaded again.
#pragma once

#include <atomic>
#include <mutex>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "scene/scene.h"

namespace pv::python {

// What a scene's loaded meshes depend on (render/scene_renderer.h load_scene_meshes).
std::string mesh_key(const Scene& scene);

class MeshCache {
 public:
  // The scene's meshes: the kept ones when the key matches, else loaded (InputError for a bad file).
  std::vector<Mesh> meshes_for(const Scene& scene);
  int loads() const { return loads_; }

 private:
  std::mutex mutex_;
  std::string key_;
  std::vector<Mesh> meshes_;
  std::atomic<int> loads_ = 0;
};

}  // namespace pv::python
