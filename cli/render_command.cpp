// polyview render SCENE [job options] [--skip-existing] [--timings]: renders the job's frames
// (or this task's share of them) and prints each file written. A mesh file as SCENE is a quick
// look (cli/quick_look_options.h): the scene that frames it, through the same path.
#include <cstdio>

#include "batch/job_work.h"
#include "batch/run_job.h"
#include "cli/backend_option.h"
#include "cli/cache_option.h"
#include "cli/commands.h"
#include "cli/job_options.h"
#include "cli/quick_look_options.h"
#include "core/event_log.h"
#include "ibr/prepare_cache.h"

namespace pv::cli {
namespace {

struct RenderParams {
  JobParams job;
  QuickLookParams quick;  // a mesh file instead of a scene
  std::string backend = "auto";
  bool skip_existing = false;
  bool timings = false;
  std::string cache;  // --cache DIR: object movies' t-DBVM caches
};

int run_render(const RenderParams& p) {
  set_default_cache_root(p.cache);
  JobParams job = p.job;
  apply_quick_look(job, p.quick);
  const JobPlan plan = plan_from_params(job);
  const TaskSelection selection = selection_from_params(job);
  const std::vector<size_t> items = select_items(plan.items.size(), selection);
  check_job_work(plan, items, "this run");
  ProgressLog log(stderr);
  RunOptions options;
  options.backend = backend_from_option(p.backend);
  options.skip_existing = p.skip_existing;
  const RunResult r = run_job(plan, items, options, log);
  if (p.timings) {
    char text[256];
    std::snprintf(text, sizeof(text),
                  "GL set-up %.3f s, rest of mesh load + upload %.3f s, render + readback %.3f s, write %.3f s "
                  "(%zu frames rendered, %zu skipped)",
                  r.setup_s, r.load_s, r.render_s, r.write_s, r.rendered, r.skipped);
    log_note("timings", text,
             {{"setup_s", r.setup_s}, {"load_s", r.load_s}, {"render_s", r.render_s}, {"write_s", r.write_s}});
  }
  return kExitOk;
}

}  // namespace

Runner add_render_command(CLI::App& app) {
  auto params = std::make_shared<RenderParams>();
  CLI::App* cmd = app.add_subcommand("render", "Render a scene's frames to PNG/EXR; prints the files written");
  add_job_options(*cmd, params->job, true);
  add_quick_look_options(*cmd, params->quick);
  add_backend_option(*cmd, params->backend);
  cmd->add_flag("--skip-existing", params->skip_existing,
                "Skip frames whose output and record (OUTPUT.record.json) match this scene; resumes a killed run");
  cmd->add_flag("--timings", params->timings, "Print the time of each stage to stderr");
  add_cache_option(*cmd, params->cache);
  return [params] { return run_render(*params); };
}

}  // namespace pv::cli
