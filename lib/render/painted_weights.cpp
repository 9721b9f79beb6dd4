#include "render/painted_weights.h"

#include <cmath>

#include "core/error.h"
#include "mesh/weights_file.h"

namespace pv {
namespace {

const VertexScalar* find_scalar(const Mesh& mesh, const std::string& name) {
  for (const VertexScalar& s : mesh.scalars)
    if (s.name == name) return &s;
  return nullptr;
}

std::string painted_pointer(int camera, const char* key) {
  return "/cameras/" + std::to_string(camera) + "/painted/" + key;
}

}  // namespace

bool scene_paints(const Scene& scene) {
  for (const ExploratoryCamera& e : scene.cameras)
    if (e.painted.enabled) return true;
  return false;
}

std::string painted_scalar_name(const Scene& scene, int camera) {
  const Painted& p = scene.cameras.at(static_cast<size_t>(camera)).painted;
  return p.file.empty() ? p.attribute : "polyview.painted." + std::to_string(camera);
}

void attach_painted_files(const Scene& scene, std::vector<Mesh>& meshes) {
  size_t total = 0;
  for (const Mesh& m : meshes) total += m.positions.size();
  for (int i = 0; i < static_cast<int>(scene.cameras.size()); ++i) {
    const Painted& p = scene.cameras[static_cast<size_t>(i)].painted;
    if (!p.enabled || p.file.empty()) continue;
    std::vector<float> values;
    try {
      values = load_weights_file(p.file, total);
    } catch (const InputError& e) {
      throw with_context(e, painted_pointer(i, "file") + " of " + scene.file);
    }
    size_t offset = 0;
    for (Mesh& m : meshes) {
      const auto begin = values.begin() + static_cast<std::ptrdiff_t>(offset);
      m.scalars.push_back({painted_scalar_name(scene, i),
                           std::vector<float>(begin, begin + static_cast<std::ptrdiff_t>(m.positions.size()))});
      offset += m.positions.size();
    }
  }
}

void check_painted_values(const Scene& scene, const std::vector<Mesh>& meshes) {
  for (int i = 0; i < static_cast<int>(scene.cameras.size()); ++i) {
    if (!scene.cameras[static_cast<size_t>(i)].painted.enabled) continue;
    const std::string name = painted_scalar_name(scene, i);
    bool found = false;
    std::string available;
    for (size_t m = 0; m < meshes.size(); ++m) {
      for (const VertexScalar& s : meshes[m].scalars) available += (available.empty() ? "" : ", ") + s.name;
      const VertexScalar* s = find_scalar(meshes[m], name);
      if (!s) continue;
      found = true;
      for (size_t v = 0; v < s->values.size(); ++v)
        if (!std::isfinite(s->values[v]))
          throw InputError(scene.file, "/meshes/" + std::to_string(m),
                           "vertex " + std::to_string(v) + " has a non-finite painted value in \"" + name +
                               "\"; expected finite values");
    }
    if (!found)
      throw InputError(scene.file, painted_pointer(i, "attribute"),
                       "no mesh has a vertex scalar \"" + name +
                           "\"; expected one the meshes have: " + (available.empty() ? "none" : available));
  }
}

std::vector<PvWeights> painted_values(const Scene& scene, const Mesh& mesh) {
  if (!scene_paints(scene)) return {};
  std::vector<PvWeights> out(mesh.positions.size(), glsl::pv_zero_weights());
  for (int i = 0; i < static_cast<int>(scene.cameras.size()); ++i) {
    if (!scene.cameras[static_cast<size_t>(i)].painted.enabled) continue;
    const VertexScalar* s = find_scalar(mesh, painted_scalar_name(scene, i));
    if (!s) continue;
    for (size_t v = 0; v < out.size() && v < s->values.size(); ++v) out[v].w[i / 4][i % 4] = s->values[v];
  }
  return out;
}

}  // namespace pv
