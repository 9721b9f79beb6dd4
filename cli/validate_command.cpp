// polyview validate SCENE: checks a scene, every frame of its animation included (and that its
// mesh files load, or for an augmented panorama that its object movies load and its SRFs solve)
// without rendering.
#include <cmath>
#include <cstdio>

#include "pano/dewarped_view.h"
#include "batch/job_plan.h"
#include "cli/commands.h"
#include "cli/job_options.h"
#include "core/error.h"
#include "ibr/captured_range.h"
#include "ibr/object_movie.h"
#include "pano/srf.h"
#include "render/scene_renderer.h"

namespace pv::cli {
namespace {

struct ValidateParams {
  std::string scene;
  std::vector<std::string> overrides;  // -D, as render, plan and verify take them
  bool skip_meshes = false;
};

// An augmented panorama: its object movies (manifests and images) load and its SRFs solve.
int validate_augmented(const ValidateParams& p, const Scene& scene) {
  const AugmentedScene& a = scene.augmented;
  std::vector<std::string> lines;
  for (size_t i = 0; i < a.srfs.size(); ++i) {
    const SrfSpec& s = a.srfs[i];
    const std::string at = "/augmented_panorama/srfs/" + std::to_string(i);
    SrfResult result;
    try {
      result = solve_srf(view_camera(s.view), {s.points[0], s.points[1], s.points[2], s.points[3]}, scene.file);
    } catch (const InputError& e) {
      throw with_context(e, scene.file, at + "/points");
    }
    lines.push_back("  " + at + " \"" + s.id + "\": " + std::to_string(result.solutions.size()) +
                    " Necker solution(s)");
  }
  for (size_t i = 0; i < a.placements.size(); ++i) {
    const ObjectMovie om = load_object_movie(a.placements[i].object_movie);
    std::vector<PanTilt> directions;
    for (const OmView& v : om.views) directions.push_back({v.pan, v.tilt});
    lines.push_back("  /augmented_panorama/placements/" + std::to_string(i) + ": " + std::to_string(om.views.size()) +
                    " views, " + describe_range(captured_range(directions)));
  }
  std::printf("%s: ok (augmented panorama: %zu placements, %zu SRFs, %zu close-ups, %dx%d, scene hash %s)\n",
              p.scene.c_str(), a.placements.size(), a.srfs.size(), a.close_ups.size(), scene.output.width,
              scene.output.height, scene.hash.c_str());
  for (const std::string& line : lines) std::printf("%s\n", line.c_str());
  return kExitOk;
}

int run_validate(const ValidateParams& p) {
  std::vector<ValueOverride> overrides;
  for (const std::string& text : p.overrides) overrides.push_back(parse_override(text));
  const SceneSource source = load_scene_source(p.scene, overrides);
  const Scene scene = frame_scene(source, source.animation.start);
  // Every frame of an animation too, as plan and render check them: a track can make a late
  // frame bad. The -o stand-in gives each frame a name (in the scene's own format, which its
  // settings were checked for); nothing is written.
  JobOptions every_frame;
  every_frame.scene = p.scene;
  every_frame.overrides = p.overrides;
  every_frame.output = "validate_####" + std::filesystem::path(scene.output.path).extension().string();
  plan_job(every_frame);
  switch (scene.mode) {
    case ProjectionMode::Augmented:
      return validate_augmented(p, scene);  // object movies and SRFs instead of meshes
    case ProjectionMode::Linear:
    case ProjectionMode::Singh:
    case ProjectionMode::Widgets:
    case ProjectionMode::Panorama:
      break;
  }
  // Meshes first: "ok" is printed only when everything loaded.
  const std::vector<Mesh> meshes = p.skip_meshes ? std::vector<Mesh>{} : load_scene_meshes(scene);
  std::printf("%s: ok (%zu meshes, %dx%d, scene hash %s)\n", p.scene.c_str(), scene.meshes.size(), scene.output.width,
              scene.output.height, scene.hash.c_str());
  // Per mesh: counts and world-space bounds, which is what one needs to aim a camera.
  for (size_t i = 0; i < meshes.size(); ++i) {
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const glm::vec3& v : meshes[i].positions) {
      const glm::vec3 w(scene.meshes[i].transform * glm::vec4(v, 1.0f));
      lo = glm::min(lo, w);
      hi = glm::max(hi, w);
    }
    std::printf("  /meshes/%zu: %zu vertices, %zu triangles, world bounds [%g %g %g] .. [%g %g %g]\n", i,
                meshes[i].positions.size(), meshes[i].indices.size() / 3, lo.x, lo.y, lo.z, hi.x, hi.y, hi.z);
  }
  return kExitOk;
}

}  // namespace

Runner add_validate_command(CLI::App& app) {
  auto params = std::make_shared<ValidateParams>();
  CLI::App* cmd = app.add_subcommand("validate", "Check a scene without rendering (exit 2 on bad input)");
  cmd->add_option("scene", params->scene, "Scene file (JSON)")->required();
  add_define_option(*cmd, params->overrides);
  cmd->add_flag("--skip-meshes", params->skip_meshes, "Do not load the mesh files");
  return [params] { return run_validate(*params); };
}

}  // namespace pv::cli
