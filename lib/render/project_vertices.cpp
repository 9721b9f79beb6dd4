#include "render/project_vertices.h"

#include <cstdio>

#include "render/scene_renderer.h"
#include "render/singh_setup.h"

namespace pv {

std::vector<ProjectedMesh> project_scene(const Scene& scene, const std::vector<Mesh>& meshes) {
  const PvCamera camera = scene_gpu_camera(scene);
  const PvSingh singh = singh_uniforms(scene);
  std::vector<ProjectedMesh> out(meshes.size());
  for (size_t m = 0; m < meshes.size(); ++m) {
    const glm::mat4& model = scene.meshes[m].transform;
    for (const glm::vec3& p : meshes[m].positions) {
      const glm::vec3 world(model * glm::vec4(p, 1.0f));
      // The vertex program's own functions: the linear camera, or Singh's blend.
      out[m].world.push_back(world);
      out[m].screen.push_back(singh.setup.x == 0 ? project_point(camera, world)
                                                 : glsl::pv_screen_from_clip(glsl::pv_singh_clip(singh, world, glsl::pv_zero_weights())));
    }
  }
  return out;
}

void write_projected_vertices_csv(const Scene& scene, const std::vector<Mesh>& meshes, std::ostream& out) {
  const PvSingh singh = singh_uniforms(scene);
  const int n = singh.setup.x;
  out << "mesh,vertex,x,y,z";
  for (int i = 0; i < n; ++i) out << ",w" << i;
  out << "\n";
  char field[128];
  const std::vector<ProjectedMesh> projected = project_scene(scene, meshes);
  for (size_t m = 0; m < projected.size(); ++m) {
    for (size_t v = 0; v < projected[m].screen.size(); ++v) {
      const glm::vec3 s = projected[m].screen[v];
      // %.9g round-trips a float exactly.
      std::snprintf(field, sizeof(field), "%zu,%zu,%.9g,%.9g,%.9g", m, v, s.x, s.y, s.z);
      out << field;
      if (n > 0) {
        const PvWeights w = glsl::pv_singh_weights(singh, projected[m].world[v], glsl::pv_zero_weights());
        for (int i = 0; i < n; ++i) {
          std::snprintf(field, sizeof(field), ",%.9g", glsl::pv_weight_at(w, i));
          out << field;
        }
      }
      out << "\n";
    }
  }
}

}  // namespace pv
