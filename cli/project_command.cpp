// polyview project SCENE -o FILE.{csv,ply,svg}: the projected vertices (canonical screen space) by the CPU twin.
#include <cstdio>
#include <sstream>

#include "cli/commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "render/project_vertices.h"
#include "render/scene_renderer.h"
#include "scene/scene_source.h"

namespace pv::cli {
namespace {

struct ProjectParams {
  std::string scene;
  std::string output;
  int frame = 0;
};

int run_project(const ProjectParams& p) {
  // The frame asked for (an animated camera moves the vertices); it was the first frame always.
  const SceneSource source = load_scene_source(p.scene, {});
  const Scene scene = frame_scene(source, p.frame);
  const std::vector<Mesh> meshes = load_scene_meshes(scene);
  if (p.output == "-") {
    write_projected_vertices_csv(scene, meshes, std::cout);
    return kExitOk;
  }
  const std::filesystem::path out(p.output);
  const std::string ext = out.extension().string();
  if (ext != ".csv" && ext != ".ply" && ext != ".svg")
    throw InputError("-o", "", "\"" + p.output + "\" is not a .csv, .ply or .svg file; expected one of those");
  // Made in memory, then written like every file polyview writes (core/atomic_file.h): a new
  // temporary, synced and renamed (it was "OUT.tmp", opened whatever was there).
  std::ostringstream file;
  if (ext == ".csv")
    write_projected_vertices_csv(scene, meshes, file);
  else if (ext == ".ply")
    write_projected_ply(scene, meshes, file);
  else
    write_projected_svg(scene, meshes, file);
  write_text_atomically(out, file.str(), "the projection");
  std::printf("%s\n", p.output.c_str());
  return kExitOk;
}

}  // namespace

Runner add_project_command(CLI::App& app) {
  auto params = std::make_shared<ProjectParams>();
  CLI::App* cmd = app.add_subcommand(
      "project",
      "Projected vertices: .csv (mesh,vertex,x,y,z[,w0..]), .ply (the projected mesh) or .svg (vector drawing)");
  cmd->add_option("scene", params->scene, "Scene file (JSON)")->required();
  cmd->add_option("-o,--output", params->output, "Output .csv, .ply or .svg file, or - for CSV on standard output")
      ->required();
  cmd->add_option("--frame", params->frame, "Frame number")->check(CLI::NonNegativeNumber);
  return [params] { return run_project(*params); };
}

}  // namespace pv::cli
