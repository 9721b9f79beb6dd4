#include "render/project_vertices.h"

#include <cstdio>
#include <span>

#include "render/cpu_projection.h"
#include "render/painted_weights.h"
#include "render/scene_projection.h"

namespace pv {
namespace {

// Mesh m's vertices in world space and through the CPU twin (the vertex program's math, batched:
// the linear camera, or Singh's blend; the widgets'), and each vertex's weights when asked for.
ProjectedMesh project_mesh(const Scene& scene, const std::vector<Mesh>& meshes, size_t m,
                           const SceneProjection& projection, std::vector<PvWeights>* weights) {
  const glm::mat4& model = scene.meshes[m].transform;
  ProjectedMesh out;
  out.world.reserve(meshes[m].positions.size());
  for (const glm::vec3& p : meshes[m].positions) out.world.push_back(glm::vec3(model * glm::vec4(p, 1.0f)));
  out.screen.resize(out.world.size());
  const std::vector<std::vector<PvWeights>>& keyframe_weights = projection.panorama.weights;
  const std::vector<PvWeights> painted =
      keyframe_weights.empty() ? painted_values(scene, meshes[m]) : keyframe_weights[m];
  std::span<PvWeights> weights_out;
  if (weights != nullptr) {
    weights->resize(out.world.size());
    weights_out = *weights;
  }
  if (projection.widgets)
    project_points(projection.singh, projection.widget.widgets, out.world, out.screen, weights_out);
  else
    project_points(projection.camera, projection.singh, out.world, painted, out.screen, weights_out);
  return out;
}

}  // namespace

std::vector<ProjectedMesh> project_scene(const Scene& scene, const std::vector<Mesh>& meshes) {
  const SceneProjection p = scene_projection(scene, &meshes);
  std::vector<ProjectedMesh> out;
  out.reserve(meshes.size());
  for (size_t m = 0; m < meshes.size(); ++m) out.push_back(project_mesh(scene, meshes, m, p, nullptr));
  return out;
}

VertexTable projected_vertex_table(const Scene& scene, const std::vector<Mesh>& meshes) {
  const SceneProjection p = scene_projection(scene, &meshes);
  const int n = p.singh.setup.x;
  VertexTable table;
  table.columns = {"mesh", "vertex", "x", "y", "z"};
  for (int i = 0; i < n; ++i)
    table.columns.push_back(std::string(1, 'w').append(std::to_string(i)));  // (GCC 12 warns on "w" + ...)
  std::vector<PvWeights> weights;
  for (size_t m = 0; m < meshes.size(); ++m) {
    const ProjectedMesh projected = project_mesh(scene, meshes, m, p, n > 0 ? &weights : nullptr);
    for (size_t v = 0; v < projected.screen.size(); ++v) {
      const glm::vec3 s = projected.screen[v];
      table.values.insert(table.values.end(), {double(m), double(v), s.x, s.y, s.z});
      for (int i = 0; i < n; ++i) table.values.push_back(glsl::pv_weight_at(weights[v], i));
    }
  }
  return table;
}

void write_projected_vertices_csv(const Scene& scene, const std::vector<Mesh>& meshes, std::ostream& out) {
  const VertexTable table = projected_vertex_table(scene, meshes);
  const size_t columns = table.columns.size();
  for (size_t c = 0; c < columns; ++c) out << (c ? "," : "") << table.columns[c];
  out << "\n";
  char field[64];
  for (size_t at = 0; at < table.values.size(); at += columns) {
    // The indices as integers; %.9g round-trips a float (every other value is one) exactly.
    std::snprintf(field, sizeof(field), "%zu,%zu", size_t(table.values[at]), size_t(table.values[at + 1]));
    out << field;
    for (size_t c = 2; c < columns; ++c) {
      std::snprintf(field, sizeof(field), ",%.9g", table.values[at + c]);
      out << field;
    }
    out << "\n";
  }
}

}  // namespace pv
