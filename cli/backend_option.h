// polyview CLI: the --backend option shared by the subcommands that make a GL context.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "core/error.h"
#include "gpu/context.h"

namespace pv::cli {

inline void add_backend_option(CLI::App& cmd, std::string& backend) {
  cmd.add_option("--backend", backend, "OpenGL context: auto (EGL, then OSMesa) | egl | osmesa")
      ->check(CLI::IsMember(enum_name_list<Backend>()))
      ->default_val("auto");
}

// The option's value, checked by IsMember.
inline Backend backend_from_option(const std::string& name) { return enum_from_name<Backend>(name).value(); }

}  // namespace pv::cli
