// polyview CLI: the comparison thresholds as options (idiff's names), shared by `compare` and by
// the golden cases' `tolerance` files that `check` reads, so both mean the same thing.
#pragma once

#include <filesystem>

#include <CLI/CLI.hpp>

#include "image/compare.h"

namespace pv::cli {

// --fail, --failpercent, --hardfail, --warn, --warnpercent into `t`.
void add_threshold_options(CLI::App& cmd, CompareThresholds& t);

// A golden case's tolerance file: threshold options, whitespace-separated, over any number of
// lines; lines starting with '#' are comments. Throws InputError naming the file when it is
// missing or holds anything else.
CompareThresholds read_tolerance_file(const std::filesystem::path& path);

}  // namespace pv::cli
