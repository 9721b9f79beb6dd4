// polyview validate SCENE: checks a scene (and that its mesh files load) without rendering.
#include <cstdio>

#include "cli/commands.h"
#include "render/scene_renderer.h"

namespace pv::cli {
namespace {

struct ValidateParams {
  std::string scene;
  bool skip_meshes = false;
};

int run_validate(const ValidateParams& p) {
  const Scene scene = load_scene(p.scene);
  size_t vertices = 0, triangles = 0;
  if (!p.skip_meshes) {
    for (const Mesh& m : load_scene_meshes(scene)) {
      vertices += m.positions.size();
      triangles += m.indices.size() / 3;
    }
  }
  std::printf("%s: ok (%zu meshes, %zu vertices, %zu triangles, %dx%d, scene hash %s)\n", p.scene.c_str(),
              scene.meshes.size(), vertices, triangles, scene.output.width, scene.output.height, scene.hash.c_str());
  return kExitOk;
}

}  // namespace

Runner add_validate_command(CLI::App& app) {
  auto params = std::make_shared<ValidateParams>();
  CLI::App* cmd = app.add_subcommand("validate", "Check a scene without rendering (exit 2 on bad input)");
  cmd->add_option("scene", params->scene, "Scene file (JSON)")->required();
  cmd->add_flag("--skip-meshes", params->skip_meshes, "Do not load the mesh files");
  return [params] { return run_validate(*params); };
}

}  // namespace pv::cli
