// polyview report: a golden folder's cases (tests/golden layout: each subfolder holds scene.json,
// reference.png or reference.exr, and a `tolerance` file of compare options), and checking one:
// render it in-process, compare with the reference, and make the report's display images.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "gpu/context.h"
#include "image/compare.h"
#include "report/golden_report.h"

namespace pv {

struct GoldenCase {
  std::string name;                 // the subfolder's name
  std::filesystem::path scene;      // <case>/scene.json
  std::filesystem::path reference;  // <case>/reference.png, else <case>/reference.exr
  std::filesystem::path tolerance;  // <case>/tolerance
};

// Every subfolder of `dir` with a scene.json, by name. Throws InputError naming the folder or
// file when `dir` is not a folder, holds no case, or a case lacks its reference or tolerance.
std::vector<GoldenCase> find_golden_cases(const std::filesystem::path& dir);

// Renders the case's frame 0 into `out_dir`/new.<reference's extension> (the scene's output path
// overridden), compares it with the reference (diff x8 beside it) and writes PNG versions of the
// three for display: reference.png, new.png, diff.png (EXR converted, sRGB). Failures to render
// (bad scene or mesh, no GL) are the result's `error`, not exceptions. Image paths in the result
// are relative to `report` (see report_relative_path).
GoldenCaseResult check_golden_case(const GoldenCase& c, const CompareThresholds& thresholds,
                                   const std::filesystem::path& out_dir, const std::filesystem::path& report,
                                   Backend backend);

}  // namespace pv
