// polyview plan SCENE [job options] --chunk-size K: the number of array tasks to submit.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "batch/job_work.h"
#include "batch/task_selection.h"
#include "cli/commands.h"
#include "cli/job_options.h"

namespace pv::cli {
namespace {

struct PlanParams {
  JobParams job;
  bool json = false;
};

int run_plan(const PlanParams& p) {
  const JobPlan plan = plan_from_params(p.job);
  const int tasks = task_count(plan.items.size(), p.job.chunk_size);
  TaskSelection chunks;  // each task's share, as `render --task-index t` will check it
  chunks.chunk_size = p.job.chunk_size;
  for (chunks.task_index = 0; chunks.task_index < tasks; ++chunks.task_index)
    check_job_work(plan, select_items(plan.items.size(), chunks), "task " + std::to_string(chunks.task_index));
  if (p.json)
    std::printf("%s\n", nlohmann::json{{"items", plan.items.size()},
                                       {"chunk_size", p.job.chunk_size},
                                       {"tasks", tasks},
                                       {"combinations", plan.combos.size()},
                                       {"frames", plan.frames.size()}}
                            .dump(2)
                            .c_str());
  else
    std::printf("%d\n", tasks);
  return kExitOk;
}

}  // namespace

Runner add_plan_command(CLI::App& app) {
  auto params = std::make_shared<PlanParams>();
  CLI::App* cmd =
      app.add_subcommand("plan", "Validate a job and print the number of array tasks to submit (--array=0-(N-1))");
  add_job_options(*cmd, params->job, false);
  cmd->add_option("--chunk-size", params->job.chunk_size, "K items per array task")
      ->required()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--json", params->json, "Print items, chunk size, tasks, combinations and frames as JSON");
  return [params] { return run_plan(*params); };
}

}  // namespace pv::cli
