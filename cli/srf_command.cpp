// polyview srf --pano FILE --view PAN,TILT,FOV --size WxH --points OX,OY,XX,XY,YX,YY,ZX,ZY:
// the shadow reference frame from four clicked cuboid vertices in a dewarped view, both Necker
// solutions (right-handed first, the default), and with -o an overlay PNG of each (Fig. 9).
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "cli/backend_option.h"
#include "cli/commands.h"
#include "cli/pano_options.h"
#include "core/error.h"
#include "image/image_io.h"
#include "image/oiio_module.h"
#include "pano/dewarp.h"
#include "pano/exposure.h"
#include "pano/srf_overlay.h"

namespace pv::cli {
namespace {

struct SrfParams {
  PanoViewOptions view;
  std::string points;
  std::string overlay_prefix;  // empty: no overlays
  bool json = false;
};

nlohmann::ordered_json vec_json(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

nlohmann::ordered_json rows_json(const glm::dmat3& m) {  // row-major: rows[i][j] = m[j][i] in glm's columns
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({m[0][i], m[1][i], m[2][i]});
  return rows;
}

// PREFIX_right.png / PREFIX_left.png; a second solution of the same handedness gets _2.
std::vector<std::string> overlay_names(const SrfResult& r, const std::string& prefix) {
  std::vector<std::string> names;
  std::set<std::string> used;
  for (const SrfSolution& s : r.solutions) {
    std::string name = prefix + (s.right_handed ? "_right" : "_left");
    if (used.count(name)) name += "_2";
    used.insert(name);
    names.push_back(name + ".png");
  }
  return names;
}

void print_text(const DewarpedView& view, const SrfClicks& k, const SrfResult& r,
                const std::vector<std::string>& files) {
  std::printf("srf: view pan %g, tilt %g, %dx%d; O (%g, %g), X (%g, %g), Y (%g, %g), Z (%g, %g); |O| = %g\n", view.pan,
              view.tilt, view.width, view.height, k.o.x, k.o.y, k.x.x, k.x.y, k.y.x, k.y.y, k.z.x, k.z.y,
              kSrfOriginDistance);
  for (size_t i = 0; i < r.solutions.size(); ++i) {
    const SrfSolution& s = r.solutions[i];
    const glm::dmat3& m = s.rotation;
    std::printf("solution %zu%s: %s-handed\n", i + 1, static_cast<int>(i) == r.default_solution ? " (default)" : "",
                s.right_handed ? "right" : "left");
    std::printf("  origin    %.6g %.6g %.6g\n", s.origin.x, s.origin.y, s.origin.z);
    std::printf("  rotation  %9.6f %9.6f %9.6f   (SRF -> PRF; columns: the SRF's x, y, z)\n", m[0][0], m[1][0],
                m[2][0]);
    std::printf("            %9.6f %9.6f %9.6f\n", m[0][1], m[1][1], m[2][1]);
    std::printf("            %9.6f %9.6f %9.6f\n", m[0][2], m[1][2], m[2][2]);
    std::printf("  edges     |OX| %.6g, |OY| %.6g, |OZ| %.6g\n", s.edge_lengths.x, s.edge_lengths.y, s.edge_lengths.z);
    std::printf("  depths    a %.6g, b %.6g, c %.6g; orthogonality error %.2g degrees\n", s.depths.x, s.depths.y,
                s.depths.z, s.orthogonality_error_degrees);
    if (!files.empty()) std::printf("  overlay   %s\n", files[i].c_str());
  }
  for (const std::string& why : r.rejected) std::printf("rejected: %s\n", why.c_str());
}

nlohmann::ordered_json result_json(const DewarpedView& view, const SrfClicks& k, const SrfResult& r,
                                   const std::vector<std::string>& files) {
  nlohmann::ordered_json solutions = nlohmann::ordered_json::array();
  for (size_t i = 0; i < r.solutions.size(); ++i) {
    const SrfSolution& s = r.solutions[i];
    nlohmann::ordered_json j = {
        {"default", static_cast<int>(i) == r.default_solution},
        {"handedness", s.right_handed ? "right" : "left"},
        {"rotation", rows_json(s.rotation)},
        {"origin", vec_json(s.origin)},
        {"ends", {{"X", vec_json(s.ends[0])}, {"Y", vec_json(s.ends[1])}, {"Z", vec_json(s.ends[2])}}},
        {"edge_lengths", {{"OX", s.edge_lengths.x}, {"OY", s.edge_lengths.y}, {"OZ", s.edge_lengths.z}}},
        {"depths", {{"a", s.depths.x}, {"b", s.depths.y}, {"c", s.depths.z}}},
        {"orthogonality_error_degrees", s.orthogonality_error_degrees}};
    if (!files.empty()) j["overlay"] = files[i];
    solutions.push_back(j);
  }
  const nlohmann::ordered_json v = {{"pan", view.pan},     {"tilt", view.tilt},
                                    {"fov_y", view.fov_y}, {"focal_px", focal_length_px(view)},
                                    {"width", view.width}, {"height", view.height}};
  auto point = [](const glm::dvec2& p) { return nlohmann::ordered_json{p.x, p.y}; };
  return {{"view", v},
          {"points", {{"O", point(k.o)}, {"X", point(k.x)}, {"Y", point(k.y)}, {"Z", point(k.z)}}},
          {"origin_distance", kSrfOriginDistance},
          {"rotation_convention", "SRF -> PRF, rows; columns are the SRF's x, y, z axes in the PRF (z up)"},
          {"solutions", solutions},
          {"rejected", r.rejected}};
}

int run_srf(const SrfParams& p) {
  preload_image_module();
  const DewarpedView view = parse_view(p.view.view, p.view.size);
  const SrfClicks clicks = parse_points(p.points);
  const PinholeCamera camera = view_camera(view);
  const SrfResult result = solve_srf(camera, clicks, "--points");
  const Panorama pano = load_options_panorama(p.view);
  std::vector<std::string> files;
  if (!p.overlay_prefix.empty()) {
    files = overlay_names(result, p.overlay_prefix);
    std::unique_ptr<GlContext> context = create_gl_context(backend_from_option(p.view.backend));
    PanoramaDewarper dewarper(*context, pano);
    Image image = dewarper.render(view);
    apply_exposure(image, p.view.exposure);
    for (size_t i = 0; i < result.solutions.size(); ++i) {
      ImageMetadata metadata;
      metadata.extra = {{"panorama", pano.file},
                        {"srf_points", p.points},
                        {"srf_handedness", result.solutions[i].right_handed ? "right" : "left"}};
      write_image(draw_srf_overlay(image, camera, result.solutions[i], clicks), files[i], ImageFormat::Png, 8,
                  metadata);
    }
  }
  if (p.json)
    std::printf("%s\n", result_json(view, clicks, result, files).dump(2).c_str());
  else
    print_text(view, clicks, result, files);
  return kExitOk;
}

}  // namespace

Runner add_srf_command(CLI::App& app) {
  auto p = std::make_shared<SrfParams>();
  CLI::App* cmd = app.add_subcommand(
      "srf", "Shadow reference frame from four clicked cuboid vertices in a dewarped view (both Necker solutions)");
  cmd->add_option("--pano", p->view.pano, "Panorama image (EXR, HDR, PNG, JPEG: any OpenImageIO reads)")->required();
  add_pano_view_options(*cmd, p->view);
  cmd->add_option("--points", p->points,
                  "OX,OY,XX,XY,YX,YY,ZX,ZY: the cuboid's vertex O and the far ends of its three edges, view pixels "
                  "(pixel (0,0) = center of the top-left pixel)")
      ->required();
  cmd->add_flag("--json", p->json, "Print one JSON document instead of text");
  cmd->add_option(
      "-o,--output", p->overlay_prefix,
      "Overlay prefix: writes PREFIX_right.png and PREFIX_left.png, the view with each solution's half-cuboid");
  return [p] { return run_srf(*p); };
}

}  // namespace pv::cli
