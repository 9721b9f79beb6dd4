// polyview render SCENE [-o PATTERN] [--frame N] [--backend B]: renders frames and prints each file written.
#include <chrono>
#include <future>
#include <cstdio>

#include "cli/backend_option.h"
#include "cli/commands.h"
#include "image/oiio_module.h"
#include "render/scene_renderer.h"

namespace pv::cli {
namespace {

// Seconds since the previous call, for --timings.
double lap(std::chrono::steady_clock::time_point& last) {
  const auto now = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(now - last).count();
  last = now;
  return seconds;
}

struct RenderParams {
  std::string scene;
  std::string output;  // overrides /output/path when set
  int frame = 0;
  std::string backend = "auto";
  bool timings = false;
};

int run_render(const RenderParams& p) {
  auto clock = std::chrono::steady_clock::now();
  Scene scene = load_scene(p.scene);
  if (!p.output.empty()) {
    scene.output.path = p.output;
    check_output_path(scene.output, false, "-o", "");
  }
  // Meshes load on a second thread while this one starts GL (context, shaders, warm-up frame).
  auto meshes = std::async(std::launch::async, [&scene] { return load_scene_meshes(scene); });
  SceneRenderer renderer(scene, backend_from_option(p.backend));
  // OpenImageIO loads on a third thread while the frame renders. Started earlier, its dlopen
  // holds the loader lock Mesa's driver loading needs, and it competes with the shader
  // compilation for the two cores (measured: 0.05-0.1 s slower one-shot, docs/BENCHMARKS.md).
  preload_image_module();
  const double setup_s = lap(clock);
  renderer.upload(meshes.get());
  if (!scene.widgets.empty()) {  // the adjusted default camera and every destination, to the log
    std::fprintf(stderr, "widgets: %s\n", renderer.widget_setup().report.c_str());
    for (const std::string& warning : renderer.widget_setup().layout.warnings) std::fprintf(stderr, "warning: %s\n", warning.c_str());
  }
  if (scene.has_panorama) std::fprintf(stderr, "panorama: %s\n", renderer.panorama_setup().report.c_str());
  const double load_s = lap(clock);
  const std::string path = frame_output_path(scene.output.path, p.frame);
  const Image image = renderer.render(p.frame);
  const double render_s = lap(clock);
  renderer.write(p.frame, image, path);
  const double write_s = lap(clock);
  std::printf("%s\n", path.c_str());
  if (p.timings)
    std::fprintf(stderr, "timings: GL set-up %.3f s, rest of mesh load + upload %.3f s, render + readback %.3f s, "
                 "write %.3f s\n", setup_s, load_s, render_s, write_s);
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
  cmd->add_flag("--timings", params->timings, "Print the time of each stage to stderr");
  return [params] { return run_render(*params); };
}

}  // namespace pv::cli
