// polyview batch: which items of a job this process renders. Strided shards (--shard i/N) or
// chunks of consecutive items (--chunk-size K --task-index t), the task index read from the
// engine's environment (Slurm arrays, Kubernetes indexed jobs, AWS Batch arrays) with "auto".
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace pv {

struct TaskSelection {
  int shard_index = -1, shard_count = 0;  // --shard i/N: items i, i+N, i+2N, ... (0 <= i < N)
  int chunk_size = 0;                     // --chunk-size K: task t renders items [t*K, (t+1)*K)
  int task_index = -1;                    // --task-index; -1 = all tasks (verify, plan)
};

// "i/N" -> shard (0-based i). Throws InputError naming "--shard" for 3/2, 0/0, -1/4, "x".
void parse_shard(const std::string& text, TaskSelection& selection);

// "N" or "auto": SLURM_ARRAY_TASK_ID, else JOB_COMPLETION_INDEX, else AWS_BATCH_JOB_ARRAY_INDEX.
// Throws InputError naming "--task-index" when "auto" finds none of them, or a value is not a
// whole number >= 0.
int resolve_task_index(const std::string& text);

// The number of array tasks for `items` in chunks of `chunk_size` (>= 1).
int task_count(size_t items, int chunk_size);

// The task (chunk, or shard) that renders `item`; -1 when the selection neither chunks nor shards.
int task_of_item(size_t item, const TaskSelection& selection);

// The items this process renders, in order. Throws InputError when the task index is beyond the
// job's tasks (it says how many there are) or the options contradict each other.
std::vector<size_t> select_items(size_t items, const TaskSelection& selection);

}  // namespace pv
