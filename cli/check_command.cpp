// polyview check DIR [--report FILE.html] [--backend B]: renders every golden case of DIR
// in-process, compares it with its reference under its tolerance, prints one line per case and
// writes an HTML report. Exit 0 when no case fails (warnings pass), 1 when any fails, 2 bad input.
#include <unistd.h>

#include <cstdio>

#include "cli/backend_option.h"
#include "cli/commands.h"
#include "cli/compare_options.h"
#include "core/event_log.h"
#include "image/image_read.h"
#include "image/oiio_module.h"
#include "report/golden_cases.h"

namespace pv::cli {
namespace {

// Removes a folder when it goes out of scope (the renders of a run without a report).
struct RemovedAtExit {
  std::filesystem::path dir;
  ~RemovedAtExit() {
    std::error_code ec;
    if (!dir.empty()) std::filesystem::remove_all(dir, ec);
  }
};

struct CheckParams {
  std::string dir;
  std::string report;  // empty: no report; the renders go to a temporary folder
  std::string backend = "auto";
};

int run_check(const CheckParams& p) {
  namespace fs = std::filesystem;
  // Every case's files and tolerance first: bad input stops the run before anything renders.
  const std::vector<GoldenCase> cases = find_golden_cases(p.dir);
  std::vector<CompareThresholds> thresholds;
  for (const GoldenCase& c : cases) {
    thresholds.push_back(read_tolerance_file(c.tolerance));
    read_image_header(c.reference);  // a reference that cannot be read is bad input, not a failed case
  }
  if (!p.report.empty() && fs::path(p.report).extension() != ".html")
    throw InputError("--report", "", "\"" + p.report + "\" is not an .html file; expected one");
  preload_image_module();
  const fs::path report = p.report.empty() ? fs::path() : fs::path(p.report);
  const fs::path images = !report.empty()
                              ? report_images_dir(report)
                              : fs::temp_directory_path() / ("polyview_check_" + std::to_string(::getpid()));
  const RemovedAtExit temporary{report.empty() ? images : fs::path()};
  std::vector<GoldenCaseResult> results;
  int failed = 0;
  for (size_t i = 0; i < cases.size(); ++i) {
    results.push_back(
        check_golden_case(cases[i], thresholds[i], images / cases[i].name, report, backend_from_option(p.backend)));
    if (verdict_failed(results.back().compare.verdict)) ++failed;
    const GoldenCaseResult& r = results.back();
    if (log_style() == LogStyle::Json)
      log_json_event("case",
                     {{"name", r.name},
                      {"verdict", verdict_name(r.compare.verdict)},
                      {"seconds", r.seconds},
                      {"summary", case_summary_line(r)}},
                     stdout);
    else
      std::printf("%s\n", case_summary_line(r).c_str()), std::fflush(stdout);
  }
  order_for_report(results);
  if (!report.empty()) write_report(report, results, ReportInfo{p.dir, p.backend});
  const std::string summary = std::to_string(results.size()) + " cases, " + std::to_string(failed) + " failed" +
                              (report.empty() ? "" : "; report: " + p.report);
  if (log_style() == LogStyle::Json)
    log_json_event("checked", {{"cases", results.size()}, {"failed", failed}, {"report", p.report}}, stdout);
  else
    std::printf("check: %s\n", summary.c_str());
  return failed > 0 ? kExitFailure : kExitOk;
}

}  // namespace

Runner add_check_command(CLI::App& app) {
  auto p = std::make_shared<CheckParams>();
  CLI::App* cmd = app.add_subcommand("check",
                                     "Render and compare every golden case of a folder; exit 0 all pass "
                                     "(warnings included), 1 any fails, 2 bad input");
  cmd->add_option("dir", p->dir,
                  "Golden folder: every subfolder a case (scene.json or a `scene` file naming one, reference.png|exr, "
                  "tolerance, "
                  "optional `frame`)")
      ->required();
  cmd->add_option("--report", p->report, "Write an HTML report here (images in FILE_images/ beside it)");
  add_backend_option(*cmd, p->backend);
  return [p] { return run_check(*p); };
}

}  // namespace pv::cli
