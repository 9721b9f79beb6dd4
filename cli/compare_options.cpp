#include "cli/compare_options.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "core/error.h"
#include "core/input_file.h"

namespace pv::cli {
namespace {

// idiff's single-dash long options and the names polyview's parser knows them by.
constexpr std::pair<const char*, const char*> kIdiffSpellings[] = {
    {"-fail", "--fail"}, {"-failpercent", "--failpercent"}, {"-hardfail", "--hardfail"},
    {"-warn", "--warn"}, {"-warnpercent", "--warnpercent"}, {"-scale", "--scale"},
};

const char* double_dash_name(const std::string& arg) {
  for (auto [idiff, ours] : kIdiffSpellings)
    if (arg == idiff) return ours;
  return nullptr;
}

}  // namespace

void add_threshold_options(CLI::App& cmd, CompareThresholds& t) {
  cmd.add_option("--fail", t.fail, "Failure threshold per channel")->default_val(1e-6);
  cmd.add_option("--failpercent", t.fail_percent, "Allow this percentage of failing pixels")->default_val(0.0);
  cmd.add_option("--hardfail", t.hard_fail, "Fail if any one pixel exceeds this");
  cmd.add_option("--warn", t.warn, "Warning threshold per channel")->default_val(1e-6);
  cmd.add_option("--warnpercent", t.warn_percent, "Allow this percentage of warning pixels")->default_val(0.0);
  std::ostringstream perceptual;
  perceptual << "Perceptual test (idiff -p): fail when the mean FLIP exceeds --flip-fail (default "
             << kPerceptualFlipFail << ")";
  cmd.add_flag("-p,--perceptual", t.perceptual, perceptual.str());
  cmd.add_flag("--flip", t.flip, "Report the mean FLIP (LDR-FLIP, Andersson et al. 2020)");
  cmd.add_option("--flip-fail", t.flip_fail, "Fail if the mean FLIP exceeds this (0..1)");
  cmd.add_option("--flip-warn", t.flip_warn, "Warn if the mean FLIP exceeds this (0..1)");
  cmd.add_option("--flip-ppd", t.flip_pixels_per_degree, "FLIP's observer: pixels per degree of visual angle")
      ->default_val(kFlipDefaultPixelsPerDegree)
      ->check(CLI::PositiveNumber);
  cmd.add_flag("--ssim", t.ssim, "Report the SSIM (Wang et al. 2004)");
  cmd.add_option("--ssim-fail", t.ssim_fail, "Fail if the SSIM is below this (-1..1)");
  cmd.add_option("--ssim-warn", t.ssim_warn, "Warn if the SSIM is below this (-1..1)");
}

std::vector<std::string> with_idiff_spellings(std::vector<std::string> args) {
  for (std::string& arg : args)
    if (const char* name = double_dash_name(arg)) arg = name;
  return args;
}

std::vector<const char*> with_idiff_spellings(int argc, char** argv) {
  std::vector<const char*> out(argv, argv + argc);
  const auto compare = std::find_if(out.begin() + std::min(argc, 1), out.end(),
                                    [](const char* arg) { return std::string(arg) == "compare"; });
  for (auto it = compare; it != out.end(); ++it)
    if (const char* name = double_dash_name(*it)) *it = name;
  return out;
}

CompareThresholds read_tolerance_file(const std::filesystem::path& path) {
  require_regular_file(path, "a tolerance file of compare options");  // a FIFO would block the open
  std::ifstream file(path);
  if (!file)
    throw InputError(path.string(), "", "cannot read the tolerance file; expected compare options such as --fail 0.1");
  std::vector<std::string> options;
  std::string line, word;
  while (std::getline(file, line)) {
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream words(line);
    while (words >> word) options.push_back(word);
  }
  options = with_idiff_spellings(std::move(options));
  std::reverse(options.begin(), options.end());  // CLI11's parse(vector) takes the arguments last first
  CompareThresholds t;
  CLI::App parser{"tolerance"};
  add_threshold_options(parser, t);
  try {
    parser.parse(options);
  } catch (const CLI::ParseError& e) {
    throw InputError(path.string(), "",
                     std::string(e.what()) +
                         "; expected compare options (--fail, --failpercent, --hardfail, --warn, --warnpercent, "
                         "-p, --flip, --flip-fail, --flip-warn, --flip-ppd, --ssim, --ssim-fail, --ssim-warn, or "
                         "idiff's -fail, -failpercent, -hardfail, -warn, -warnpercent)");
  }
  return t;
}

}  // namespace pv::cli
