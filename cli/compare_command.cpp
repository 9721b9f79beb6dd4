// polyview compare A B: idiff-style image comparison; exit 0 pass, 1 warn, 2 fail, 3 different
// sizes or channel counts, 4 a file that cannot be read (idiff's codes).
#include <cstdio>
#include <map>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/compare_options.h"
#include "core/error.h"
#include "image/compare.h"

namespace pv::cli {
namespace {

struct CompareParams {
  std::string a, b, diff;
  CompareThresholds thresholds;
  float scale = 1.0f;
  DiffMap diff_map = DiffMap::Absolute;
  bool json = false;
};

void print_json(const CompareResult& r) {
  nlohmann::json j = {{"verdict", verdict_name(r.verdict)},
                      {"width", r.width},
                      {"height", r.height},
                      {"max_error", r.max_error},
                      {"max_pixel", {r.max_x, r.max_y}},
                      {"max_channel", r.max_channel},
                      {"mean_error", r.mean_error},
                      {"rms_error", r.rms_error},
                      {"psnr", r.psnr},
                      {"warn_pixels", r.warn_pixels},
                      {"fail_pixels", r.fail_pixels},
                      {"pixels", r.pixels},
                      {"warn_percent", r.warn_percent},
                      {"fail_percent", r.fail_percent}};
  if (r.flip_mean) j["flip"] = {{"mean", *r.flip_mean}, {"max", r.flip_max}};
  if (r.ssim) j["ssim"] = *r.ssim;
  if (!r.message.empty()) j["message"] = r.message;
  std::printf("%s\n", j.dump(2).c_str());
}

void print_text(const CompareParams& p, const CompareResult& r) {
  const CompareThresholds& t = p.thresholds;
  std::printf("Comparing \"%s\" and \"%s\"\n", p.a.c_str(), p.b.c_str());
  if (r.pixels > 0) {
    std::printf("  Mean error = %.6g\n  RMS error = %.6g\n  Peak SNR = %.6g\n", r.mean_error, r.rms_error, r.psnr);
    std::printf("  Max error  = %.6g @ (%d, %d, channel %d)\n", r.max_error, r.max_x, r.max_y, r.max_channel);
    std::printf("  %lld pixels (%.4g%%) over %g\n", r.warn_pixels, r.warn_percent, t.warn);
    std::printf("  %lld pixels (%.4g%%) over %g\n", r.fail_pixels, r.fail_percent, t.fail);
  }
  if (r.flip_mean)
    std::printf("  Mean FLIP = %.6g (max %.6g, %.4g pixels per degree)\n", *r.flip_mean, r.flip_max,
                t.flip_pixels_per_degree);
  if (r.ssim) std::printf("  SSIM = %.6g\n", *r.ssim);
  const char* word = r.verdict == CompareVerdict::Pass   ? "PASS"
                     : r.verdict == CompareVerdict::Warn ? "WARNING"
                                                         : "FAILURE";
  std::printf("%s\n", word);
}

int run_compare(const CompareParams& p) {
  CompareResult r;
  try {
    r = compare_images(p.a, p.b, p.thresholds, p.diff, p.scale, p.diff_map);
  } catch (const RuntimeFailure& e) {
    // Not main's exit 1, which here would read as "warn": the image module could not be loaded.
    std::fprintf(stderr, "polyview: %s\n", e.what());
    return static_cast<int>(CompareVerdict::FileError);
  }
  // A file that cannot be read: nothing was compared, so no report; one line, as any bad input.
  if (!p.json && r.verdict == CompareVerdict::FileError && !r.message.empty()) {
    std::fprintf(stderr, "%s\n", escape_control_characters(r.message).c_str());
    return static_cast<int>(r.verdict);
  }
  if (p.json)
    print_json(r);
  else
    print_text(p, r);
  // The report stays on stdout; what went wrong (a file, the sizes) is one line on stderr.
  if (!r.message.empty()) {
    std::fflush(stdout);
    std::fprintf(stderr, "%s\n", escape_control_characters(r.message).c_str());
  }
  return static_cast<int>(r.verdict);
}

}  // namespace

Runner add_compare_command(CLI::App& app) {
  auto p = std::make_shared<CompareParams>();
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Compare two images (idiff semantics and its single-dash spellings): exit 0 pass, 1 warn, 2 fail, "
      "3 different sizes, 4 a file cannot be read");
  cmd->add_option("a", p->a, "First image")->required();
  cmd->add_option("b", p->b, "Second image (the reference)")->required();
  add_threshold_options(*cmd, p->thresholds);
  cmd->add_option("-o,--diff", p->diff, "Write the difference image here (--diff-map)");
  cmd->add_option("--scale", p->scale, "Scale factor for the absolute difference image")->default_val(1.0f);
  const std::map<std::string, DiffMap> maps = {{"absolute", DiffMap::Absolute}, {"flip", DiffMap::Flip}};
  cmd->add_option("--diff-map", p->diff_map, "absolute: |A - B| * scale; flip: the FLIP error map (magma)")
      ->transform(CLI::CheckedTransformer(maps))
      ->default_str("absolute");
  cmd->add_flag("--json", p->json, "Print the metrics as JSON");
  return [p] { return run_compare(*p); };
}

}  // namespace pv::cli
