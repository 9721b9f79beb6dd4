#include "render/project_vertices.h"

#include <cstdio>

#include "render/scene_renderer.h"
#include "render/singh_setup.h"

namespace pv {

void write_projected_vertices_csv(const Scene& scene, const std::vector<Mesh>& meshes, std::ostream& out) {
  const PvCamera camera = scene_gpu_camera(scene);
  const PvSingh singh = singh_uniforms(scene);
  const int n = singh.setup.x;
  out << "mesh,vertex,x,y,z";
  for (int i = 0; i < n; ++i) out << ",w" << i;
  out << "\n";
  char field[128];
  for (size_t m = 0; m < meshes.size(); ++m) {
    const glm::mat4& model = scene.meshes[m].transform;
    for (size_t v = 0; v < meshes[m].positions.size(); ++v) {
      const glm::vec3 world(model * glm::vec4(meshes[m].positions[v], 1.0f));
      // The vertex program's own functions: the linear camera, or Singh's blend.
      const glm::vec3 s = n == 0 ? project_point(camera, world)
                                 : glsl::pv_screen_from_clip(glsl::pv_singh_clip(singh, world, 0.0f));
      // %.9g round-trips a float exactly.
      std::snprintf(field, sizeof(field), "%zu,%zu,%.9g,%.9g,%.9g", m, v, s.x, s.y, s.z);
      out << field;
      if (n > 0) {
        const PvWeights w = glsl::pv_singh_weights(singh, world, 0.0f);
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
