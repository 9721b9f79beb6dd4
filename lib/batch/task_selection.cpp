#include "batch/task_selection.h"

#include <charconv>
#include <cstdlib>

#include "core/error.h"

namespace pv {
namespace {

// A whole number >= 0 that fits an int, else -1.
int whole_number(std::string_view text) {
  int value = -1;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return (text.empty() || ec != std::errc() || end != text.data() + text.size() || value < 0) ? -1 : value;
}

}  // namespace

void parse_shard(const std::string& text, TaskSelection& s) {
  const size_t slash = text.find('/');
  const int i = slash == std::string::npos ? -1 : whole_number(std::string_view(text).substr(0, slash));
  const int n = slash == std::string::npos ? -1 : whole_number(std::string_view(text).substr(slash + 1));
  if (i < 0 || n < 1 || i >= n)
    throw InputError("", "--shard",
                     "is \"" + text + "\"; expected i/N with N >= 1 and 0 <= i < N (shards count from 0)");
  s.shard_index = i;
  s.shard_count = n;
}

int resolve_task_index(const std::string& text) {
  if (text != "auto") {
    const int value = whole_number(text);
    if (value < 0)
      throw InputError("", "--task-index", "is \"" + text + "\"; expected a whole number >= 0 or \"auto\"");
    return value;
  }
  for (const char* name : {"SLURM_ARRAY_TASK_ID", "JOB_COMPLETION_INDEX", "AWS_BATCH_JOB_ARRAY_INDEX"}) {
    const char* value = std::getenv(name);
    if (!value) continue;
    const int index = whole_number(value);
    if (index < 0)
      throw InputError("", "--task-index",
                       std::string("auto: ") + name + " is \"" + value + "\"; expected a whole number >= 0");
    return index;
  }
  throw InputError("", "--task-index",
                   "auto: none of SLURM_ARRAY_TASK_ID, JOB_COMPLETION_INDEX, AWS_BATCH_JOB_ARRAY_INDEX "
                   "is set; expected to run inside an array job, or the index given");
}

int task_count(size_t items, int chunk_size) {
  return static_cast<int>((items + static_cast<size_t>(chunk_size) - 1) / static_cast<size_t>(chunk_size));
}

int task_of_item(size_t item, const TaskSelection& s) {
  if (s.chunk_size > 0) return static_cast<int>(item / static_cast<size_t>(s.chunk_size));
  if (s.shard_count > 0) return static_cast<int>(item % static_cast<size_t>(s.shard_count));
  return -1;
}

std::vector<size_t> select_items(size_t items, const TaskSelection& s) {
  if (s.chunk_size > 0 && s.shard_count > 0)
    throw InputError("", "--shard", "cannot be combined with --chunk-size; expected one way of splitting the job");
  if (s.task_index >= 0 && s.chunk_size <= 0)
    throw InputError("", "--task-index", "needs --chunk-size K (the items per task); expected it given");
  std::vector<size_t> out;
  if (s.chunk_size > 0 && s.task_index >= 0) {
    const int tasks = task_count(items, s.chunk_size);
    if (s.task_index >= tasks)
      throw InputError("", "--task-index",
                       std::to_string(s.task_index) + " is beyond the " + std::to_string(tasks) +
                           " tasks of this job (" + std::to_string(items) + " items, chunk size " +
                           std::to_string(s.chunk_size) + "); expected an index from 0 to " +
                           std::to_string(tasks - 1));
    const size_t first = static_cast<size_t>(s.task_index) * static_cast<size_t>(s.chunk_size);
    for (size_t i = first; i < std::min(items, first + static_cast<size_t>(s.chunk_size)); ++i) out.push_back(i);
    return out;
  }
  for (size_t i = 0; i < items; ++i)
    if (s.shard_count == 0 || static_cast<int>(i % static_cast<size_t>(s.shard_count)) == s.shard_index)
      out.push_back(i);
  return out;
}

}  // namespace pv
