// Which share of a batch's sessions one task makes. Shard I of N (1-based on the command line)
// takes the sessions whose place in the manifest is I-1 modulo N: a fixed share, the same on
// whatever machine runs it, and every session in exactly one shard.
//
// Without --shard, a scheduler's environment tells it: a Slurm job array
// (SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN, SLURM_ARRAY_TASK_COUNT, SLURM_ARRAY_TASK_STEP)
// or a Kubernetes Indexed Job (JOB_COMPLETION_INDEX, with the count from --shards or the
// manifest, since the pod is not told it).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace gamecomic::batch {

struct Shard {
  int index = 0;  // 0-based
  int count = 1;
  std::string from;  // what set it, for messages: "--shard", "Slurm array task 3"

  // "2/4"
  std::string str() const;
};

// "I/N" with 1 <= I <= N. Throws UsageError.
Shard parseShard(const std::string& text);

// The value of an environment variable, nullopt when unset.
using Environment = std::function<std::optional<std::string>(const char* name)>;
Environment processEnvironment();

// The shard the scheduler's variables give, or the whole batch (0 of 1) when none are set.
// `count` is the shard count from --shards or the manifest, 0 when neither gives one. Without
// it, a Slurm array task is shard (id - min) / step of the array's task count; with it, the
// task's id is the shard, so a part of the array can be submitted again (--array=3,7).
// Throws UsageError for variables that do not make a shard.
Shard shardFromEnvironment(const Environment& environment, int count);

// The places in the manifest of the sessions of this shard, in manifest order.
std::vector<size_t> sessionsOfShard(const Shard& shard, size_t sessions);

}  // namespace gamecomic::batch
