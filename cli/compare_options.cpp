#include "cli/compare_options.h"

#include <fstream>
#include <string>

#include "core/error.h"
#include "core/input_file.h"

namespace pv::cli {

void add_threshold_options(CLI::App& cmd, CompareThresholds& t) {
  cmd.add_option("--fail", t.fail, "Failure threshold per channel")->default_val(1e-6);
  cmd.add_option("--failpercent", t.fail_percent, "Allow this percentage of failing pixels")->default_val(0.0);
  cmd.add_option("--hardfail", t.hard_fail, "Fail if any one pixel exceeds this");
  cmd.add_option("--warn", t.warn, "Warning threshold per channel")->default_val(1e-6);
  cmd.add_option("--warnpercent", t.warn_percent, "Allow this percentage of warning pixels")->default_val(0.0);
}

CompareThresholds read_tolerance_file(const std::filesystem::path& path) {
  require_regular_file(path, "a tolerance file of compare options");  // a FIFO would block the open
  std::ifstream file(path);
  if (!file)
    throw InputError(path.string(), "", "cannot read the tolerance file; expected compare options such as --fail 0.1");
  std::string options, line;
  while (std::getline(file, line)) {
    const size_t first = line.find_first_not_of(" \t\r");
    if (first != std::string::npos && line[first] != '#') options += line + " ";
  }
  CompareThresholds t;
  CLI::App parser{"tolerance"};
  add_threshold_options(parser, t);
  try {
    parser.parse(options, false);
  } catch (const CLI::ParseError& e) {
    throw InputError(path.string(), "",
                     std::string(e.what()) +
                         "; expected compare options (--fail, --failpercent, "
                         "--hardfail, --warn, --warnpercent)");
  }
  return t;
}

}  // namespace pv::cli
