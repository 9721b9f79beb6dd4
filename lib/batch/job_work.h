// polyview batch: the work a run or an array task takes on, checked against the
// job_pixel_samples limit (core/resource_limits.h) before any frame renders, so that a sweep or
// frame-range typo on a farm ends in a message, not in a task that runs for days.
#pragma once

#include <string>
#include <vector>

#include "batch/job_plan.h"

namespace pv {

// Output width x height x samples, summed over the given items of the plan (their output size
// and samples cannot change within a combination: plan_job checks the structure).
double job_pixel_samples(const JobPlan& plan, const std::vector<size_t>& items);

// Throws InputError naming the scene file and `who` ("this run", "task 3") when the items'
// pixel samples are more than the limit.
void check_job_work(const JobPlan& plan, const std::vector<size_t>& items, const std::string& who);

}  // namespace pv
