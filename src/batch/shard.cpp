#include "batch/shard.h"

#include <cstdlib>

#include "core/error.h"
#include "core/text.h"

namespace gamecomic::batch {
namespace {

// A whole number from a variable, or a UsageError naming it.
long long numberOf(const Environment& environment, const char* name, long long fallback,
                   long long min) {
  const auto text = environment(name);
  if (!text) return fallback;
  const auto value = parseInteger(*text);
  if (!value || *value < min || *value > 1'000'000'000) {
    throw UsageError(std::string(name) + "='" + *text + "' is not a whole number of at least " +
                     std::to_string(min));
  }
  return *value;
}

}  // namespace

std::string Shard::str() const { return std::to_string(index + 1) + "/" + std::to_string(count); }

Shard parseShard(const std::string& text) {
  const size_t slash = text.find('/');
  const auto index =
      slash == std::string::npos ? std::nullopt : parseInteger(text.substr(0, slash));
  const auto count =
      slash == std::string::npos ? std::nullopt : parseInteger(text.substr(slash + 1));
  if (!index || !count || *count < 1 || *count > 100000 || *index < 1 || *index > *count) {
    throw UsageError("--shard: '" + text +
                     "' is not I/N, shard I of N counted from 1 (1/2 and 2/2 are the halves)");
  }
  return Shard{static_cast<int>(*index - 1), static_cast<int>(*count), "--shard"};
}

Environment processEnvironment() {
  return [](const char* name) -> std::optional<std::string> {
    const char* value = std::getenv(name);
    if (!value) return std::nullopt;
    return std::string(value);
  };
}

Shard shardFromEnvironment(const Environment& environment, int count) {
  if (environment("SLURM_ARRAY_TASK_ID")) {
    const long long id = numberOf(environment, "SLURM_ARRAY_TASK_ID", 0, 0);
    const long long min = numberOf(environment, "SLURM_ARRAY_TASK_MIN", 0, 0);
    const long long step = numberOf(environment, "SLURM_ARRAY_TASK_STEP", 1, 1);
    if (!environment("SLURM_ARRAY_TASK_COUNT")) {
      throw UsageError(
          "SLURM_ARRAY_TASK_ID is set without SLURM_ARRAY_TASK_COUNT: give --shard I/N");
    }
    const long long tasks = numberOf(environment, "SLURM_ARRAY_TASK_COUNT", 1, 1);
    if (count > 0) {
      // The count given: the task's id is the shard (0 to count-1), so that some tasks of an
      // array can be submitted again on their own (--array=3,7).
      if (id >= count) {
        throw UsageError("Slurm array task " + std::to_string(id) + " is not one of the " +
                         std::to_string(count) + " shards: submit --array=0-" +
                         std::to_string(count - 1) + " or a part of it");
      }
      return Shard{static_cast<int>(id), count, "Slurm array task " + std::to_string(id)};
    }
    if (id < min || (id - min) % step != 0 || (id - min) / step >= tasks) {
      throw UsageError("Slurm array task " + std::to_string(id) + " is not one of the " +
                       std::to_string(tasks) + " tasks from " + std::to_string(min) +
                       " by steps of " + std::to_string(step));
    }
    return Shard{static_cast<int>((id - min) / step), static_cast<int>(tasks),
                 "Slurm array task " + std::to_string(id)};
  }
  if (environment("JOB_COMPLETION_INDEX")) {
    const long long index = numberOf(environment, "JOB_COMPLETION_INDEX", 0, 0);
    if (count <= 0) {
      throw UsageError(
          "JOB_COMPLETION_INDEX is set but not the number of shards: give --shards N (the Job's "
          "completions) or shards = N in the manifest");
    }
    if (index >= count) {
      throw UsageError("JOB_COMPLETION_INDEX=" + std::to_string(index) + " is not below the " +
                       std::to_string(count) + " shards");
    }
    return Shard{static_cast<int>(index), count,
                 "Kubernetes completion index " + std::to_string(index)};
  }
  return Shard{0, 1, "the whole batch"};
}

std::vector<size_t> sessionsOfShard(const Shard& shard, size_t sessions) {
  std::vector<size_t> mine;
  const auto count = static_cast<size_t>(shard.count);
  for (size_t i = static_cast<size_t>(shard.index); i < sessions; i += count) mine.push_back(i);
  return mine;
}

}  // namespace gamecomic::batch
