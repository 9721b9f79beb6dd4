// polyview compare A B: idiff-style image comparison; exit 0 pass, 1 warn, 2 fail.
#include <cstdio>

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
  if (!r.message.empty()) j["message"] = r.message;
  std::printf("%s\n", j.dump(2).c_str());
}

void print_text(const CompareParams& p, const CompareResult& r) {
  std::printf("Comparing \"%s\" and \"%s\"\n", p.a.c_str(), p.b.c_str());
  if (r.pixels > 0) {
    std::printf("  Mean error = %.6g\n  RMS error = %.6g\n  Peak SNR = %.6g\n", r.mean_error, r.rms_error, r.psnr);
    std::printf("  Max error  = %.6g @ (%d, %d, channel %d)\n", r.max_error, r.max_x, r.max_y, r.max_channel);
    std::printf("  %lld pixels (%.4g%%) over %g\n", r.warn_pixels, r.warn_percent, p.thresholds.warn);
    std::printf("  %lld pixels (%.4g%%) over %g\n", r.fail_pixels, r.fail_percent, p.thresholds.fail);
  }
  if (!r.message.empty()) std::printf("  %s\n", r.message.c_str());
  const char* word = r.verdict == CompareVerdict::Pass   ? "PASS"
                     : r.verdict == CompareVerdict::Warn ? "WARNING"
                                                         : "FAILURE";
  std::printf("%s\n", word);
}

int run_compare(const CompareParams& p) {
  const CompareResult r = compare_images(p.a, p.b, p.thresholds, p.diff, p.scale);
  if (!p.json && r.pixels == 0 && !r.message.empty()) {  // not compared (a bad file): one line, as any bad input
    std::fprintf(stderr, "%s\n", escape_control_characters(r.message).c_str());
    return static_cast<int>(r.verdict);
  }
  if (p.json)
    print_json(r);
  else
    print_text(p, r);
  return static_cast<int>(r.verdict);
}

}  // namespace

Runner add_compare_command(CLI::App& app) {
  auto p = std::make_shared<CompareParams>();
  CLI::App* cmd = app.add_subcommand("compare", "Compare two images (idiff semantics): exit 0 pass, 1 warn, 2 fail");
  cmd->add_option("a", p->a, "First image")->required();
  cmd->add_option("b", p->b, "Second image (the reference)")->required();
  add_threshold_options(*cmd, p->thresholds);
  cmd->add_option("-o,--diff", p->diff, "Write the difference image |A - B| * scale here");
  cmd->add_option("--scale", p->scale, "Scale factor for the difference image")->default_val(1.0f);
  cmd->add_flag("--json", p->json, "Print the metrics as JSON");
  return [p] { return run_compare(*p); };
}

}  // namespace pv::cli
