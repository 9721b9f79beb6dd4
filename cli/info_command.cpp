// polyview info [--backend B] [--json]: the GL context polyview would render with, and its limits.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli/backend_option.h"
#include "cli/commands.h"
#include "core/version.h"

namespace pv::cli {
namespace {

struct InfoParams {
  std::string backend = "auto";
  bool json = false;
};

int run_info(const InfoParams& p) {
  // Throws RuntimeFailure (exit 1) listing every backend tried when none works.
  const auto context = create_gl_context(backend_from_option(p.backend));
  const ContextInfo& i = context->info();
  if (p.json) {
    nlohmann::json j = {{"polyview", kPolyviewVersion},
                        {"backend", i.backend},
                        {"device", i.device},
                        {"vendor", i.vendor},
                        {"renderer", i.renderer},
                        {"version", i.version},
                        {"glsl_version", i.glsl_version},
                        {"max_samples", i.max_samples},
                        {"max_texture_size", i.max_texture_size},
                        {"max_renderbuffer_size", i.max_renderbuffer_size},
                        {"max_uniform_block_size", i.max_uniform_block_size}};
    std::printf("%s\n", j.dump(2).c_str());
    return kExitOk;
  }
  std::printf("polyview %s\n", kPolyviewVersion);
  std::printf("backend:                %s%s%s\n", i.backend.c_str(), i.device.empty() ? "" : " ", i.device.c_str());
  std::printf("GL_VENDOR:              %s\nGL_RENDERER:            %s\nGL_VERSION:             %s\n", i.vendor.c_str(),
              i.renderer.c_str(), i.version.c_str());
  std::printf("GLSL:                   %s\n", i.glsl_version.c_str());
  std::printf("GL_MAX_SAMPLES:         %d\nGL_MAX_TEXTURE_SIZE:    %d\n", i.max_samples, i.max_texture_size);
  std::printf("GL_MAX_RENDERBUFFER_SIZE: %d\nGL_MAX_UNIFORM_BLOCK_SIZE: %d\n", i.max_renderbuffer_size,
              i.max_uniform_block_size);
  return kExitOk;
}

}  // namespace

Runner add_info_command(CLI::App& app) {
  auto p = std::make_shared<InfoParams>();
  CLI::App* cmd = app.add_subcommand("info", "Print the OpenGL backend, renderer, version and limits");
  add_backend_option(*cmd, p->backend);
  cmd->add_flag("--json", p->json, "Print as JSON");
  return [p] { return run_info(*p); };
}

}  // namespace pv::cli
