// polyview validate SCENE: checks a scene (and that its mesh files load) without rendering.
#include <cmath>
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
  cmd->add_flag("--skip-meshes", params->skip_meshes, "Do not load the mesh files");
  return [params] { return run_validate(*params); };
}

}  // namespace pv::cli
