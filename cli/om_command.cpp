// polyview om capture|validate|prepare|rectify: object movies (the augmented-panoramas paper).
//   capture SCENE_OR_MESH --pan A:B:STEP --tilt A:B:STEP --size WxH -o DIR: renders an object movie;
//   validate DIR: checks a manifest and its images, prints the views' range and triangles;
//   prepare DIR: t-DBVM's per-triangle depth maps, cached in DIR/prepared (prepare_cache.h);
//   rectify DIR --pan P --tilt T -o DIR: the triangle holding a direction, its weights, and its
//   three views rectified (eq. 3) as PNGs.
#include <cstdio>
#include <string>

#include "core/event_log.h"
#include "cli/backend_option.h"
#include "cli/cache_option.h"
#include "cli/commands.h"
#include "ibr/capture_object_movie.h"
#include "ibr/prepare_cache.h"
#include "ibr/rectification.h"
#include "image/image_io.h"
#include "image/oiio_module.h"

namespace pv::cli {
namespace {

struct CaptureParams {
  CaptureSettings settings;             // the options that need no parsing go straight in
  std::string pan, tilt, size, output;  // parsed in run_capture
  std::string backend = "auto";
};

struct ValidateParams {
  std::string folder;
};

struct PrepareParams {
  std::string folder;
  PrepareOptions options;
  bool no_anchors = false;
  std::string cache;  // --cache DIR
};

struct RectifyParams {
  std::string folder, output;
  double pan = 0.0, tilt = 0.0;
};

void parse_size(const std::string& text, CaptureSettings& s) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X'))
    throw InputError("--size", "", "\"" + text + "\" is not WxH; expected e.g. 640x480");
  s.width = w;
  s.height = h;
}

// The flag that sets each capture setting, for the library's messages ("--tilt: has 95; ...").
const CaptureNames kCaptureFlags{"--pan", "--tilt", "--jitter", "--size", "--fov", "--radius"};

int run_capture(const CaptureParams& p) {
  CaptureSettings s = p.settings;
  s.names = kCaptureFlags;
  s.pan = parse_angle_steps(p.pan, s.names.pan);
  s.tilt = parse_angle_steps(p.tilt, s.names.tilt);
  parse_size(p.size, s);
  s.output = p.output;
  const ObjectMovie om = capture_object_movie(
      s, backend_from_option(p.backend), [](int done, int count) { log_progress("capture", "view", done, count); });
  log_result("output", "file", om.manifest);
  char radius[32];
  std::snprintf(radius, sizeof(radius), "%.6g", om.radius);
  log_note("capture",
           std::to_string(om.views.size()) + " views, radius " + radius + ", " + describe_range(captured_range([&] {
             std::vector<PanTilt> d;
             for (const OmView& v : om.views) d.push_back({v.pan, v.tilt});
             return d;
           }())));
  return kExitOk;
}

int run_validate(const ValidateParams& p) {
  preload_image_module();
  const ObjectMovie om = load_object_movie(p.folder);
  const Intrinsics& k = om.views[0].intrinsics;
  std::printf("%s: %zu views, %dx%d, radius %.6g\n", om.manifest.c_str(), om.views.size(), k.width, k.height,
              om.radius);
  if (om.views.size() >= 3) {
    const ViewTriangulation t = triangulate_views(om);
    std::printf("range: %s; %zu triangles\n", describe_range(t.range).c_str(), t.triangles.size());
  }
  return kExitOk;
}

int run_prepare(const PrepareParams& p) {
  preload_image_module();
  const ObjectMovie om = load_object_movie(p.folder);
  const ViewTriangulation t = triangulate_views(om);
  PrepareOptions options = p.options;
  options.depth.matching.anchors = !p.no_anchors;
  options.cache_root = p.cache;
  const PrepareSummary s = prepare_object_movie(
      om, t, options, [](int done, int count) { log_progress("prepare", "triangle", done, count); },
      [](const std::string& warning) { log_note("warning", warning); });
  std::string summary = om.manifest + ": " + std::to_string(s.triangles) + " triangles: " +
                        std::to_string(s.computed) + " computed (" + std::to_string(s.repaired) + " repaired), " +
                        std::to_string(s.reused) + " up to date";
  if (s.computed > 0) {
    char per[64];
    std::snprintf(per, sizeof(per), ", %.2f s per computed triangle", s.compute_seconds / s.computed);
    summary += per;
  }
  summary += "; cache " + s.cache.string();
  log_result("prepared", "summary", summary);
  return kExitOk;
}

int run_rectify(const RectifyParams& p) {
  preload_image_module();
  const ObjectMovie om = load_object_movie(p.folder);
  const ViewTriangulation t = triangulate_views(om);
  const TriangleHit hit = locate_direction(t, p.pan, p.tilt);
  const ViewTriangle& triangle = t.triangles[hit.triangle];
  std::fprintf(stderr, "triangle %d: views %d %d %d, weights %.6f %.6f %.6f\n", hit.triangle, triangle.views[0],
               triangle.views[1], triangle.views[2], hit.weights[0], hit.weights[1], hit.weights[2]);
  const Rectification r = rectify_triangle(om, triangle);
  const std::array<Image, 3> images = rectify_images(om, r);
  for (int k = 0; k < 3; ++k) {
    char name[48];
    std::snprintf(name, sizeof(name), "rectified_%d_view_%04d.png", k, r.views[k]);
    const std::filesystem::path path = std::filesystem::path(p.output) / name;
    ImageMetadata metadata;
    metadata.extra = {{"om_view", std::to_string(r.views[k])}, {"om_triangle", std::to_string(hit.triangle)}};
    write_image(images[k], path, ImageFormat::Png, 8, metadata);
    std::printf("%s\n", path.string().c_str());
  }
  return kExitOk;
}

}  // namespace

Runner add_om_command(CLI::App& app) {
  CLI::App* om = app.add_subcommand("om", "Object movies: capture, validate, prepare, rectify");
  om->require_subcommand(1);

  auto capture = std::make_shared<CaptureParams>();
  CLI::App* c =
      om->add_subcommand("capture", "Render an object movie of a mesh or a scene's meshes; prints the manifest");
  c->add_option("source", capture->settings.source,
                "Scene (.json), mesh file, or built-in mesh (sphere, box, helix, knotted_mug)")
      ->required();
  c->add_option("--pan", capture->pan, "Pan angles A:B:STEP in degrees (about the up axis, clockwise seen from above; 0 = the first camera)")
      ->required();
  c->add_option("--tilt", capture->tilt, "Tilt angles A:B:STEP in degrees, in [-90, 90]")->required();
  c->add_option("--size", capture->size, "Image size WxH in pixels")->required();
  c->add_option("-o,--output", capture->output, "Output folder (images and manifest.json)")->required();
  c->add_option("--radius", capture->settings.radius,
                "Acquisition sphere radius (world units; default: the object fills ~87%)")
      ->check(CLI::PositiveNumber);
  c->add_option("--fov", capture->settings.fov_y, "Vertical field of view in degrees")->default_val(30.0);
  c->add_option("--jitter", capture->settings.jitter,
                "Perturb each angle by up to this many degrees (the manifest records the true angles)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--seed", capture->settings.seed, "Seed of the jitter")->check(CLI::Range(0u, 2147483647u));
  c->add_option("--samples", capture->settings.samples, "MSAA samples per pixel")
      ->check(CLI::Range(1, 64))
      ->default_val(4);
  add_backend_option(*c, capture->backend);

  auto validate = std::make_shared<ValidateParams>();
  CLI::App* v =
      om->add_subcommand("validate", "Check an object movie's manifest and images; print its range and triangles");
  v->add_option("folder", validate->folder, "Object movie folder (or its manifest.json)")->required();

  auto prepare = std::make_shared<PrepareParams>();
  CLI::App* pr =
      om->add_subcommand("prepare", "Compute and cache each triangle's rectification and depth maps (t-DBVM)");
  pr->add_option("folder", prepare->folder, "Object movie folder (or its manifest.json)")->required();
  pr->add_flag("--force", prepare->options.force, "Recompute every triangle, even those up to date");
  pr->add_flag("--no-anchors", prepare->no_anchors, "Match without the anchor-point term (for comparison)");
  pr->add_option("--max-disparities", prepare->options.depth.max_disparities,
                 "Search range per pair at matching resolution, pixels (wider pairs are matched scaled down)")
      ->check(CLI::Range(16, 1024))
      ->default_val(256);
  add_cache_option(*pr, prepare->cache);

  auto rectify = std::make_shared<RectifyParams>();
  CLI::App* r = om->add_subcommand("rectify", "Write the rectified views (eq. 3) of the triangle holding a direction");
  r->add_option("folder", rectify->folder, "Object movie folder (or its manifest.json)")->required();
  r->add_option("--pan", rectify->pan, "Desired direction's pan, degrees")->required();
  r->add_option("--tilt", rectify->tilt, "Desired direction's tilt, degrees")->required();
  r->add_option("-o,--output", rectify->output, "Output folder")->required();

  return [=] {
    if (c->parsed()) return run_capture(*capture);
    if (v->parsed()) return run_validate(*validate);
    if (pr->parsed()) return run_prepare(*prepare);
    return run_rectify(*rectify);
  };
}

}  // namespace pv::cli
