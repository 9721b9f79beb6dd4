// polyview batch: renders the selected items of a job. One renderer and one copy of the meshes
// serve every item whose scene has the same structure; frames are encoded and written (with
// their records) on a writer thread while the next one renders.
#pragma once

#include <cstdio>
#include <vector>

#include "batch/job_plan.h"
#include "core/progress.h"
#include "gpu/context.h"

namespace pv {

struct RunOptions {
  Backend backend = Backend::Auto;
  bool skip_existing = false;  // skip items whose output and record are complete (frame_record.h)
  bool print_outputs = true;   // each file written, on stdout
  bool log_setup = true;       // a widget layout or panorama set-up, on stderr, when a renderer is made
};

struct RunResult {
  size_t rendered = 0, skipped = 0;
  // Seconds in each stage (--timings): GL set-up with its warm-up frame, the rest of mesh loading
  // and upload, render + readback, encode + write (on the writer thread, overlapping renders).
  double setup_s = 0.0, load_s = 0.0, render_s = 0.0, write_s = 0.0;
};

// Throws InputError for bad input met while rendering (a mesh file), RuntimeFailure (or another
// exception) for the rest; frames finished before a failure stay written, with their records.
RunResult run_job(const JobPlan& plan, const std::vector<size_t>& items, const RunOptions& options, ProgressLog& log);

}  // namespace pv
