// polyview morph DIR: novel views of an object movie by t-DBVM (the
// augmented-panoramas paper, eq. 4) from its prepared triangles (`polyview om
// prepare`).
//   morph DIR --pan P --tilt T -o view.png
//   morph DIR --path P0:T0,P1:T1,... --frames N -o frames/morph_####.png
#include <cstdio>
#include <filesystem>

#include "core/event_log.h"
#include "batch/output_pattern.h"
#include "batch/task_selection.h"
#include "cli/cache_option.h"
#include "cli/commands.h"
#include "core/enum_names.h"
#include "core/error.h"
#include "ibr/direction_path.h"
#include "ibr/novel_views.h"
#include "image/image_io.h"
#include "image/oiio_module.h"

namespace pv::cli {
namespace {

struct MorphParams {
  std::string folder, output, path;
  double pan = 0.0, tilt = 0.0;
  int frames = 1;
  std::string rotation = "blended";
  bool no_anchors = false;
  std::string shard;  // --shard i/N: frames i, i+N, ... of the path
  std::string cache;  // --cache DIR
};

ImageFormat format_of(const std::string& output) {
  const std::string ext = std::filesystem::path(output).extension().string();
  if (ext == ".png" || ext == ".PNG") return ImageFormat::Png;
  if (ext == ".exr" || ext == ".EXR") return ImageFormat::Exr;
  throw InputError("-o", "", "\"" + output + "\" ends in \"" + ext + "\"; expected .png or .exr");
}

int run_morph(const MorphParams& p, bool has_path) {
  const ImageFormat format = format_of(p.output);
  std::vector<PanTilt> directions{{p.pan, p.tilt}};
  if (has_path) directions = sample_direction_path(parse_direction_path(p.path, "--path"), p.frames, "--path");
  if (directions.size() > 1 && !pattern_has_frame(p.output))
    throw InputError("-o", "",
                     "\"" + p.output + "\" names one file for " + std::to_string(directions.size()) +
                         " frames; expected a frame placeholder such as ####");
  preload_image_module();
  NovelViewOptions options;
  options.morph.rotation = enum_from_name<MorphRotation>(p.rotation).value();  // IsMember-checked
  options.prepare.depth.matching.anchors = !p.no_anchors;
  options.prepare.cache_root = p.cache;
  NovelViews views(load_object_movie(p.folder), options,
                   [](const std::string& warning) { log_note("warning", warning); });
  // Every direction is checked before the first frame is written.
  for (const PanTilt& d : directions) locate_direction(views.triangulation(), d.pan, d.tilt);
  for (size_t f = 0; f < directions.size(); ++f) {
    const PanTilt& d = directions[f];
    const Image image = views.view(d.pan, d.tilt);
    const std::string output = has_path ? expand_output_pattern(p.output, {int(f), "", {}}, "-o") : p.output;
    ImageMetadata metadata;
    metadata.extra = {
        {"om_pan", std::to_string(d.pan)}, {"om_tilt", std::to_string(d.tilt)}, {"om_rotation", p.rotation}};
    write_image(image, output, format, format == ImageFormat::Png ? 8 : 16, metadata);
    log_result("output", "file", output);
  }
  if (views.triangles_computed() > 0)
    log_note("morph", std::to_string(views.triangles_computed()) +
                          " triangle(s) were not prepared and were computed now (run `polyview om prepare " + p.folder +
                          "` first)");
  return kExitOk;
}

}  // namespace

Runner add_morph_command(CLI::App& app) {
  auto p = std::make_shared<MorphParams>();
  CLI::App* m = app.add_subcommand("morph",
                                   "Novel views of an object movie by t-DBVM "
                                   "(eq. 4), from its prepared triangles");
  m->add_option("folder", p->folder, "Object movie folder (or its manifest.json)")->required();
  CLI::Option* pan = m->add_option("--pan", p->pan, "Desired direction's pan, degrees");
  CLI::Option* tilt = m->add_option("--tilt", p->tilt, "Desired direction's tilt, degrees");
  CLI::Option* path = m->add_option("--path", p->path,
                                    "A sequence: waypoints PAN:TILT,PAN:TILT,... joined by "
                                    "great-circle arcs");
  CLI::Option* frames = m->add_option("--frames", p->frames,
                                      "Frames along --path, evenly spaced by "
                                      "arc length (both ends included)")
                            ->check(CLI::Range(1, 1000000));
  m->add_option("-o,--output", p->output,
                "Output image (.png or .exr); with --path a pattern such as "
                "morph_####.png")
      ->required();
  m->add_option("--rotation", p->rotation,
                "De-rectification: blended (the paper's quaternion blend) or "
                "exact (looks at the object's center)")
      ->check(CLI::IsMember(enum_name_list<MorphRotation>()))
      ->default_val("blended");
  m->add_flag("--no-anchors", p->no_anchors, "Use (and prepare) depth maps matched without the anchor-point term");
  add_cache_option(*m, p->cache);
  pan->needs(tilt);
  tilt->needs(pan);
  path->excludes(pan)->excludes(tilt);
  frames->needs(path);
  return [=] {
    if (!path->count() && !pan->count()) throw InputError("", "", "expected --pan and --tilt, or --path");
    return run_morph(*p, path->count() > 0);
  };
}

}  // namespace pv::cli
