// polyview CLI: the --backend option shared by the subcommands that make a GL context.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "core/error.h"
#include "gpu/context.h"

namespace pv::cli {

inline void add_backend_option(CLI::App& cmd, std::string& backend) {
  cmd.add_option("--backend", backend, "OpenGL context: auto (EGL, then OSMesa) | egl | osmesa")
      ->check(CLI::IsMember({"auto", "egl", "osmesa"}))
      ->default_val("auto");
}

inline Backend backend_from_option(const std::string& name) {
  Backend b = Backend::Auto;
  parse_backend(name, b);
  return b;
}

}  // namespace pv::cli
