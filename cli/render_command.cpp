// polyview render SCENE [-o PATTERN] [--frame N] [--backend B]: renders frames and prints each file written.
#include <cstdio>

#include "cli/backend_option.h"
#include "cli/commands.h"
#include "render/scene_renderer.h"

namespace pv::cli {
namespace {

struct RenderParams {
  std::string scene;
  std::string output;  // overrides /output/path when set
  int frame = 0;
  std::string backend = "auto";
};

int run_render(const RenderParams& p) {
  Scene scene = load_scene(p.scene);
  if (!p.output.empty()) {
    scene.output.path = p.output;
    check_output_path(scene.output, false, "-o", "");
  }
  const std::vector<Mesh> meshes = load_scene_meshes(scene);
  SceneRenderer renderer(scene, meshes, backend_from_option(p.backend));
  const std::string path = frame_output_path(scene.output.path, p.frame);
  renderer.render_to_file(p.frame, path);
  std::printf("%s\n", path.c_str());
  return kExitOk;
}

}  // namespace

Runner add_render_command(CLI::App& app) {
  auto params = std::make_shared<RenderParams>();
  CLI::App* cmd = app.add_subcommand("render", "Render a scene to PNG/EXR; prints the files written");
  cmd->add_option("scene", params->scene, "Scene file (JSON)")->required();
  cmd->add_option("-o,--output", params->output, "Output path pattern (.png/.exr; '#' run = frame number)");
  cmd->add_option("--frame", params->frame, "Frame number to render")->check(CLI::NonNegativeNumber);
  add_backend_option(*cmd, params->backend);
  return [params] { return run_render(*params); };
}

}  // namespace pv::cli
