#include "report/golden_report.h"

#include <algorithm>
#include <cstdio>

#include "core/atomic_file.h"
#include "core/error.h"

namespace pv {
namespace {

int rank(const GoldenCaseResult& c) {
  switch (c.compare.verdict) {
    case CompareVerdict::Fail:
    case CompareVerdict::DifferentSize:
    case CompareVerdict::FileError:
      return 0;
    case CompareVerdict::Warn:
      return 1;
    case CompareVerdict::Pass:
      return 2;
  }
  return 0;
}

std::string number(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof(text), format, v);
  return text;
}

}  // namespace

void order_for_report(std::vector<GoldenCaseResult>& cases) {
  std::stable_sort(cases.begin(), cases.end(), [](const GoldenCaseResult& a, const GoldenCaseResult& b) {
    return rank(a) != rank(b) ? rank(a) < rank(b) : a.name < b.name;
  });
}

std::string case_summary_line(const GoldenCaseResult& c) {
  const CompareResult& r = c.compare;
  const char* word = r.verdict == CompareVerdict::Pass ? "PASS" : r.verdict == CompareVerdict::Warn ? "WARN" : "FAIL";
  std::string line = std::string(word) + " " + c.name + ": ";
  if (!c.error.empty()) return line + c.error;
  char metrics[256];
  std::snprintf(metrics, sizeof(metrics),
                "max %.4g, mean %.4g, RMS %.4g, PSNR %.4g dB, %.4g%% of pixels over %g (allowed %g%%), %.4g%% over %g",
                r.max_error, r.mean_error, r.rms_error, r.psnr, r.fail_percent, c.thresholds.fail,
                c.thresholds.fail_percent, r.warn_percent, c.thresholds.warn);
  if (r.pixels == 0) return line + r.message;
  line += metrics;
  if (r.flip_mean) line += ", mean FLIP " + number("%.4g", *r.flip_mean);
  if (r.ssim) line += ", SSIM " + number("%.6g", *r.ssim);
  if (!r.message.empty()) line += "; " + r.message;
  return line;
}

std::filesystem::path report_images_dir(const std::filesystem::path& report) {
  return report.parent_path() / (report.stem().string() + "_images");
}

std::string report_relative_path(const std::filesystem::path& report, const std::filesystem::path& file) {
  const std::filesystem::path dir =
      (report.empty() ? std::filesystem::current_path() : std::filesystem::absolute(report).parent_path())
          .lexically_normal();
  return std::filesystem::absolute(file).lexically_normal().lexically_relative(dir).generic_string();
}

void write_report(const std::filesystem::path& report, const std::vector<GoldenCaseResult>& cases,
                  const ReportInfo& info) {
  // A new temporary, synced and renamed, like every file polyview writes (core/atomic_file.h).
  write_text_atomically(report, report_html(cases, info), "the report");
}

}  // namespace pv
