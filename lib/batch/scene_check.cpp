#include "batch/scene_check.h"

#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "ibr/captured_range.h"
#include "ibr/object_movie.h"
#include "pano/dewarped_view.h"
#include "pano/srf.h"
#include "render/scene_renderer.h"

namespace pv {
namespace {

// An augmented panorama: its SRFs solve and its object movies (manifests and images) load.
void check_augmented(SceneCheck& check) {
  const Scene& scene = check.scene;
  const AugmentedScene& a = scene.augmented;
  for (size_t i = 0; i < a.srfs.size(); ++i) {
    const SrfSpec& s = a.srfs[i];
    const std::string at = "/augmented_panorama/srfs/" + std::to_string(i);
    SrfResult result;
    try {
      result = solve_srf(view_camera(s.view), {s.points[0], s.points[1], s.points[2], s.points[3]}, scene.file);
    } catch (const InputError& e) {
      throw with_context(e, scene.file, at + "/points");
    }
    check.srfs.push_back({at, s.id, result.solutions.size()});
  }
  for (size_t i = 0; i < a.placements.size(); ++i) {
    const ObjectMovie om = load_object_movie(a.placements[i].object_movie);
    std::vector<PanTilt> directions;
    for (const OmView& v : om.views) directions.push_back({v.pan, v.tilt});
    check.placements.push_back({"/augmented_panorama/placements/" + std::to_string(i), om.views.size(),
                                describe_range(captured_range(directions))});
  }
}

MeshCheck mesh_check(const Mesh& mesh, const glm::mat4& transform) {
  MeshCheck c{mesh.positions.size(), mesh.indices.size() / 3, glm::vec3(INFINITY), glm::vec3(-INFINITY)};
  for (const glm::vec3& v : mesh.positions) {
    const glm::vec3 w(transform * glm::vec4(v, 1.0f));
    c.lo = glm::min(c.lo, w);
    c.hi = glm::max(c.hi, w);
  }
  return c;
}

}  // namespace

SceneCheck check_scene(const JobOptions& job, bool load_meshes) {
  std::vector<ValueOverride> overrides;
  for (const std::string& text : job.overrides) overrides.push_back(parse_override(text));
  const SceneSource source = job.document.is_null()
                                 ? load_scene_source(job.scene, overrides)
                                 : scene_source_from_document(job.scene, std::filesystem::path(job.scene).parent_path(),
                                                              job.document, overrides);
  SceneCheck check;
  check.scene = frame_scene(source, source.animation.start);
  // Every frame too, as plan and render check them. The -o stand-in gives each frame a name (in
  // the scene's own format, which its settings were checked for); nothing is written.
  JobOptions every_frame = job;
  every_frame.output = "validate_####" + std::filesystem::path(check.scene.output.path).extension().string();
  plan_job(every_frame);
  if (check.scene.mode == ProjectionMode::Augmented) {
    check_augmented(check);  // object movies and SRFs instead of meshes
    return check;
  }
  if (!load_meshes) return check;
  const std::vector<Mesh> meshes = load_scene_meshes(check.scene);
  for (size_t i = 0; i < meshes.size(); ++i)
    check.meshes.push_back(mesh_check(meshes[i], check.scene.meshes[i].transform));
  return check;
}

}  // namespace pv
