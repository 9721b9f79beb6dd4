// polyview dewarp PANO --view PAN,TILT,FOV --size WxH -o OUT.png|exr: a pinhole view from the
// panorama center, rendered on the GPU (docs/PANORAMAS.md). PNG: sRGB(clamp(2^EV x radiance)),
// 8 bits; EXR: linear float, no exposure.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "core/event_log.h"
#include "cli/backend_option.h"
#include "cli/commands.h"
#include "cli/pano_options.h"
#include "core/error.h"
#include "image/image_io.h"
#include "image/oiio_module.h"
#include "pano/dewarp.h"
#include "pano/exposure.h"

namespace pv::cli {
namespace {

struct DewarpParams {
  PanoViewOptions view;
  std::string output;
};

std::string view_text(const DewarpedView& v) {
  char s[160];
  std::snprintf(s, sizeof(s), "pan %g, tilt %g, %s %g, %dx%d", v.pan, v.tilt, v.focal_px > 0 ? "focal px" : "fov_y",
                v.focal_px > 0 ? v.focal_px : v.fov_y, v.width, v.height);
  return s;
}

int run_dewarp(const DewarpParams& p) {
  preload_image_module();  // OIIO loads while the options are checked and the context is made
  const std::filesystem::path out(p.output);
  const std::string ext = out.extension().string();
  if (ext != ".png" && ext != ".exr")
    throw InputError("-o", "", p.output + " is not a .png or .exr file; expected one of those");
  const bool exr = ext == ".exr";
  if (exr && p.view.exposure != 0.0)
    throw InputError(
        "--exposure", "",
        "applies to 8-bit output only; expected a .png output (EXR output is the panorama's linear radiance)");
  const DewarpedView view = parse_view(p.view.view, p.view.size);
  const Panorama pano = load_options_panorama(p.view);
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<GlContext> context = create_gl_context(backend_from_option(p.view.backend));
  PanoramaDewarper dewarper(*context, pano);
  Image image = dewarper.render(view);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  apply_exposure(image, exr ? 0.0 : p.view.exposure);
  ImageMetadata metadata;
  metadata.extra = {{"panorama", pano.file},
                    {"projection", std::string(enum_name(pano.projection))},
                    {"view", view_text(view)},
                    {"exposure", exr ? "linear" : std::to_string(p.view.exposure)}};
  write_image(image, out, exr ? ImageFormat::Exr : ImageFormat::Png, exr ? 32 : 8, metadata);
  char report[256];
  std::snprintf(report, sizeof(report),
                "%s, %s; %d mip levels, up to %d trilinear probes a pixel; GPU set-up and render %.0f ms (%s)",
                view_text(view).c_str(), std::string(enum_name(pano.projection)).c_str(),
                dewarper.filtering().mip_levels, dewarper.filtering().max_probes, ms, context->info().renderer.c_str());
  log_note("dewarp", report);
  log_result("output", "file", p.output);
  return kExitOk;
}

}  // namespace

Runner add_dewarp_command(CLI::App& app) {
  auto p = std::make_shared<DewarpParams>();
  CLI::App* cmd = app.add_subcommand(
      "dewarp", "Render a pinhole view (pan, tilt, fov) of an equirectangular or cylindrical panorama");
  cmd->add_option("panorama", p->view.pano, "Panorama image (EXR, HDR, PNG, JPEG: any OpenImageIO reads)")->required();
  add_pano_view_options(*cmd, p->view);
  cmd->add_option("-o,--output", p->output, "Output image: .png (8-bit sRGB after --exposure) or .exr (linear float)")
      ->required();
  return [p] { return run_dewarp(*p); };
}

}  // namespace pv::cli
