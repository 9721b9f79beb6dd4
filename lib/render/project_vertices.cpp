#include "render/project_vertices.h"

#include <cstdio>

#include "render/scene_renderer.h"

namespace pv {

void write_projected_vertices_csv(const Scene& scene, const std::vector<Mesh>& meshes, std::ostream& out) {
  const PvCamera camera = scene_gpu_camera(scene);
  out << "mesh,vertex,x,y,z\n";
  char line[128];
  for (size_t m = 0; m < meshes.size(); ++m) {
    const glm::mat4& model = scene.meshes[m].transform;
    for (size_t v = 0; v < meshes[m].positions.size(); ++v) {
      const glm::vec3 world(model * glm::vec4(meshes[m].positions[v], 1.0f));
      const glm::vec3 s = project_point(camera, world);
      // %.9g round-trips a float exactly.
      std::snprintf(line, sizeof(line), "%zu,%zu,%.9g,%.9g,%.9g\n", m, v, s.x, s.y, s.z);
      out << line;
    }
  }
}

}  // namespace pv
