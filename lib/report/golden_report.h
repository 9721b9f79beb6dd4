// polyview report: the outcome of checking golden cases (render, compare with the reference) and
// the HTML page that shows them, failures first, with reference / new / diff side by side.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "image/compare.h"

namespace pv {

// One golden case after it was rendered and compared.
struct GoldenCaseResult {
  std::string name;              // the case's folder name
  CompareResult compare;         // verdict and metrics; message says why it could not be compared
  CompareThresholds thresholds;  // from the case's tolerance file
  std::string error;             // the render failed (scene, mesh, GL): its diagnostic; verdict is Fail
  double seconds = 0.0;          // render + compare, wall clock
  // Display images (PNG) as paths relative to the report's folder; empty when there is none.
  std::string reference_image, new_image, diff_image;
};

// What the page says about the run as a whole.
struct ReportInfo {
  std::string golden_dir;  // the folder that was checked, as given
  std::string backend;     // auto | egl | osmesa
};

// Failures first, then warnings, then passes; by name within each.
void order_for_report(std::vector<GoldenCaseResult>& cases);

// One line for a terminal: "FAIL helix: max 0.82, mean ..., 3.2% of pixels over 0.1 (allowed 0.5%)".
std::string case_summary_line(const GoldenCaseResult& c);

// The folder beside `report` that holds its images: "out/report.html" -> "out/report_images".
std::filesystem::path report_images_dir(const std::filesystem::path& report);

// `file` relative to the folder of `report` (both taken from the working directory when relative),
// with '/' separators: what an <img src> in the report needs so the folder can be moved whole.
// An empty `report` means the working directory.
std::string report_relative_path(const std::filesystem::path& report, const std::filesystem::path& file);

// The whole page (self-contained but for the images it references).
std::string report_html(const std::vector<GoldenCaseResult>& cases, const ReportInfo& info);

// Writes the page to `report` atomically (a temporary file beside it, renamed); creates the folder.
// Throws RuntimeFailure naming the file when it cannot.
void write_report(const std::filesystem::path& report, const std::vector<GoldenCaseResult>& cases,
                  const ReportInfo& info);

}  // namespace pv
