// Shards: every session in exactly one shard, and the shard a scheduler's variables give.
#include "batch/shard.h"

#include <catch2/catch.hpp>
#include <map>

#include "core/error.h"

using namespace gamecomic;
using namespace gamecomic::batch;

namespace {

Environment environmentOf(std::map<std::string, std::string> variables) {
  return [variables](const char* name) -> std::optional<std::string> {
    const auto found = variables.find(name);
    if (found == variables.end()) return std::nullopt;
    return found->second;
  };
}

}  // namespace

TEST_CASE("every session is in exactly one shard, whatever the number of shards") {
  for (const size_t sessions : {0, 1, 2, 7, 100}) {
    for (const int count : {1, 2, 3, 8, 150}) {
      std::vector<int> seen(sessions, 0);
      for (int index = 0; index < count; ++index) {
        const auto mine = sessionsOfShard(Shard{index, count, ""}, sessions);
        for (size_t i = 1; i < mine.size(); ++i) CHECK(mine[i - 1] < mine[i]);
        for (const size_t place : mine) ++seen.at(place);
        // Shares differ by one session at most.
        CHECK(mine.size() >= sessions / static_cast<size_t>(count));
        CHECK(mine.size() <= sessions / static_cast<size_t>(count) + 1);
      }
      for (const int times : seen) CHECK(times == 1);
    }
  }
}

TEST_CASE("a shard on the command line is I/N counted from 1") {
  const Shard second = parseShard("2/4");
  CHECK(second.index == 1);
  CHECK(second.count == 4);
  CHECK(second.str() == "2/4");
  for (const char* bad : {"0/4", "5/4", "2", "2/0", "-1/2", "a/b", "1/2/3", ""})
    CHECK_THROWS_AS(parseShard(bad), UsageError);
}

TEST_CASE("a Slurm job array's task is a shard of as many as the array has tasks") {
  const Shard shard = shardFromEnvironment(environmentOf({{"SLURM_ARRAY_TASK_ID", "3"},
                                                          {"SLURM_ARRAY_TASK_MIN", "0"},
                                                          {"SLURM_ARRAY_TASK_COUNT", "4"}}),
                                           0);
  CHECK(shard.index == 3);
  CHECK(shard.count == 4);
  // --array=10-16:2 has tasks 10, 12, 14 and 16.
  const Shard stepped = shardFromEnvironment(environmentOf({{"SLURM_ARRAY_TASK_ID", "14"},
                                                            {"SLURM_ARRAY_TASK_MIN", "10"},
                                                            {"SLURM_ARRAY_TASK_STEP", "2"},
                                                            {"SLURM_ARRAY_TASK_COUNT", "4"}}),
                                             0);
  CHECK(stepped.index == 2);
  CHECK(stepped.count == 4);
  // With the count given, the task's id is the shard: tasks 3 and 7 of 8 submitted again alone.
  const Shard again = shardFromEnvironment(environmentOf({{"SLURM_ARRAY_TASK_ID", "7"},
                                                          {"SLURM_ARRAY_TASK_MIN", "3"},
                                                          {"SLURM_ARRAY_TASK_COUNT", "2"}}),
                                           8);
  CHECK(again.index == 7);
  CHECK(again.count == 8);
  CHECK_THROWS_WITH(shardFromEnvironment(environmentOf({{"SLURM_ARRAY_TASK_ID", "8"},
                                                        {"SLURM_ARRAY_TASK_MIN", "0"},
                                                        {"SLURM_ARRAY_TASK_COUNT", "9"}}),
                                         8),
                    Catch::Contains("--array=0-7"));
  CHECK_THROWS_AS(shardFromEnvironment(environmentOf({{"SLURM_ARRAY_TASK_ID", "5"},
                                                      {"SLURM_ARRAY_TASK_MIN", "0"},
                                                      {"SLURM_ARRAY_TASK_COUNT", "4"}}),
                                       0),
                  UsageError);
  CHECK_THROWS_WITH(
      shardFromEnvironment(
          environmentOf({{"SLURM_ARRAY_TASK_ID", "x"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}), 0),
      Catch::Contains("SLURM_ARRAY_TASK_ID='x'"));
  CHECK_THROWS_AS(shardFromEnvironment(environmentOf({{"SLURM_ARRAY_TASK_ID", "0"}}), 0),
                  UsageError);
}

TEST_CASE("a Kubernetes completion index needs the count from --shards or the manifest") {
  const Shard shard = shardFromEnvironment(environmentOf({{"JOB_COMPLETION_INDEX", "2"}}), 3);
  CHECK(shard.index == 2);
  CHECK(shard.count == 3);
  CHECK_THROWS_WITH(shardFromEnvironment(environmentOf({{"JOB_COMPLETION_INDEX", "2"}}), 0),
                    Catch::Contains("--shards"));
  CHECK_THROWS_AS(shardFromEnvironment(environmentOf({{"JOB_COMPLETION_INDEX", "3"}}), 3),
                  UsageError);
}

TEST_CASE("with no scheduler's variables the shard is the whole batch") {
  const Shard whole = shardFromEnvironment(environmentOf({}), 4);
  CHECK(whole.index == 0);
  CHECK(whole.count == 1);
}
