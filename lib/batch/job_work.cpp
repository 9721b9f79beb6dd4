#include "batch/job_work.h"

#include <cstdio>
#include <map>

#include "core/error.h"
#include "core/resource_limits.h"

namespace pv {

double job_pixel_samples(const JobPlan& plan, const std::vector<size_t>& items) {
  std::map<size_t, double> per_frame;  // combination -> pixel samples of one of its frames
  double total = 0.0;
  for (size_t i : items) {
    const size_t combo = plan.items.at(i).combo;
    auto at = per_frame.find(combo);
    if (at == per_frame.end()) {
      const OutputSettings& o = combo_base_scene(plan, combo).output;
      at = per_frame.emplace(combo, static_cast<double>(o.width) * o.height * o.samples).first;
    }
    total += at->second;
  }
  return total;
}

void check_job_work(const JobPlan& plan, const std::vector<size_t>& items, const std::string& who) {
  const double work = job_pixel_samples(plan, items);
  const long long limit = resource_limits().job_pixel_samples;
  if (work <= static_cast<double>(limit)) return;
  char amount[32];
  std::snprintf(amount, sizeof amount, "%.4g", work);
  throw InputError(plan.scene_file, "/output",
                   who + " renders " + std::to_string(items.size()) + (items.size() == 1 ? " frame" : " frames") +
                       ", " + amount + " pixel samples in all (width x height x samples x frames), more than " +
                       limit_text("job_pixel_samples", limit) + "; or split the job with --shard or --chunk-size");
}

}  // namespace pv
