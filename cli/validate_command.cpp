// polyview validate SCENE: checks a scene, every frame of its animation included (and that its
// mesh files load, or for an augmented panorama that its object movies load and its SRFs solve)
// without rendering (batch/scene_check.h), and prints what it found.
#include <cstdio>

#include "batch/scene_check.h"
#include "cli/commands.h"
#include "cli/job_options.h"

namespace pv::cli {
namespace {

struct ValidateParams {
  std::string scene;
  std::vector<std::string> overrides;  // -D, as render, plan and verify take them
  bool skip_meshes = false;
};

void print_augmented(const ValidateParams& p, const SceneCheck& check) {
  const Scene& scene = check.scene;
  const AugmentedScene& a = scene.augmented;
  std::printf("%s: ok (augmented panorama: %zu placements, %zu SRFs, %zu close-ups, %dx%d, scene hash %s)\n",
              p.scene.c_str(), a.placements.size(), a.srfs.size(), a.close_ups.size(), scene.output.width,
              scene.output.height, scene.hash.c_str());
  for (const SrfCheck& s : check.srfs)
    std::printf("  %s \"%s\": %zu Necker solution(s)\n", s.pointer.c_str(), s.id.c_str(), s.solutions);
  for (const PlacementCheck& c : check.placements)
    std::printf("  %s: %zu views, %s\n", c.pointer.c_str(), c.views, c.range.c_str());
}

int run_validate(const ValidateParams& p) {
  JobOptions job;
  job.scene = p.scene;
  job.overrides = p.overrides;
  // "ok" is printed only when everything loaded.
  const SceneCheck check = check_scene(job, !p.skip_meshes);
  const Scene& scene = check.scene;
  if (scene.mode == ProjectionMode::Augmented) {
    print_augmented(p, check);
    return kExitOk;
  }
  std::printf("%s: ok (%zu meshes, %dx%d, scene hash %s)\n", p.scene.c_str(), scene.meshes.size(), scene.output.width,
              scene.output.height, scene.hash.c_str());
  for (size_t i = 0; i < check.meshes.size(); ++i) {
    const MeshCheck& m = check.meshes[i];
    std::printf("  /meshes/%zu: %zu vertices, %zu triangles, world bounds [%g %g %g] .. [%g %g %g]\n", i, m.vertices,
                m.triangles, m.lo.x, m.lo.y, m.lo.z, m.hi.x, m.hi.y, m.hi.z);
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
