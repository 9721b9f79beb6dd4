// polyview CLI: the --cache option of the subcommands that prepare object movies' t-DBVM
// triangles (render, morph, om prepare): where computed entries go (ibr/prepare_cache.h).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace pv::cli {

inline void add_cache_option(CLI::App& cmd, std::string& cache) {
  cmd.add_option("--cache", cache,
                 "Folder for object movies' prepared triangles, one subfolder per object movie (default: OM/prepared, "
                 "or $XDG_CACHE_HOME/polyview when the object movie's folder is read-only)");
}

}  // namespace pv::cli
