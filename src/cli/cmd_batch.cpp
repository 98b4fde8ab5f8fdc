// gamecomic batch MANIFEST and gamecomic gallery OUT: the books of many sessions, sharded the
// way a scheduler runs them, and the library page over them once every shard is done.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "batch/batch.h"
#include "batch/library.h"
#include "batch/manifest.h"
#include "batch/shard.h"
#include "cli/commands.h"
#include "core/error.h"
#include "core/text.h"
#include "scener/script_cache.h"

namespace gamecomic::cli {
namespace {

struct BatchCommandOptions {
  std::string manifest;
  std::string output;
  std::optional<std::string> shard;  // absent, not empty, when not given
  std::optional<int> shards;
  int jobs = 0;
};

const char* statusWord(batch::SessionOutcome::Status status) {
  switch (status) {
    case batch::SessionOutcome::Status::kMade:
      return "made";
    case batch::SessionOutcome::Status::kSkipped:
      return "already done";
    case batch::SessionOutcome::Status::kBusy:
      return "busy";
    case batch::SessionOutcome::Status::kFailed:
      return "FAILED";
  }
  return "";
}

void printOutcome(const batch::SessionOutcome& outcome, size_t done, size_t total) {
  std::printf("[%zu/%zu] %s: %s", done, total, terminalSafe(outcome.folder).c_str(),
              statusWord(outcome.status));
  if (outcome.status == batch::SessionOutcome::Status::kMade)
    std::printf(", %d book%s of %d pages in %.1f s", outcome.books, outcome.books == 1 ? "" : "s",
                outcome.pages, outcome.seconds);
  std::printf("\n");
  for (const auto& warning : outcome.warnings)
    std::fprintf(stderr, "gamecomic: warning: %s: %s\n", terminalSafe(outcome.folder).c_str(),
                 terminalSafe(warning).c_str());
  std::fflush(stdout);
}

void runBatchCommand(const BatchCommandOptions& options) {
  const batch::Manifest manifest = batch::readManifest(options.manifest);
  if (options.jobs < 0)
    throw UsageError("--jobs: " + std::to_string(options.jobs) + " threads make no sense");
  if (options.shards && *options.shards < 1)
    throw UsageError("--shards: " + std::to_string(*options.shards) +
                     " shards make no sense; give a number of shards, 1 or more");
  const int count = options.shards ? *options.shards : manifest.shards;
  batch::BatchOptions batchOptions;
  batchOptions.output = options.output;
  batchOptions.jobs = options.jobs;
  batchOptions.cacheDir = scener::defaultCacheDir();
  if (options.shard) {
    batchOptions.shard = batch::parseShard(*options.shard);
    if (options.shards && *options.shards != batchOptions.shard.count) {
      throw UsageError("--shard " + *options.shard + " and --shards " +
                       std::to_string(*options.shards) + " disagree on the number of shards");
    }
  } else {
    batchOptions.shard = batch::shardFromEnvironment(batch::processEnvironment(), count);
  }
  const size_t mine = batch::sessionsOfShard(batchOptions.shard, manifest.sessions.size()).size();
  std::printf("batch %s: shard %s (%s), %zu of %zu sessions, into %s\n",
              terminalSafe(options.manifest).c_str(), batchOptions.shard.str().c_str(),
              batchOptions.shard.from.c_str(), mine, manifest.sessions.size(),
              terminalSafe(options.output).c_str());
  std::fflush(stdout);
  const batch::BatchSummary summary = batch::runBatch(manifest, batchOptions, printOutcome);
  using Status = batch::SessionOutcome::Status;
  std::printf("shard %s: %d made, %d already done, %d busy, %d failed\n",
              batchOptions.shard.str().c_str(), summary.count(Status::kMade),
              summary.count(Status::kSkipped), summary.count(Status::kBusy),
              summary.count(Status::kFailed));
  for (const auto& outcome : summary.sessions) {
    if (outcome.status == Status::kFailed || outcome.status == Status::kBusy) {
      std::fprintf(stderr, "gamecomic: %s (%s): %s\n", terminalSafe(outcome.folder).c_str(),
                   terminalSafe(outcome.log).c_str(), terminalSafe(outcome.error).c_str());
    }
  }
  if (!summary.allSucceeded()) {
    throw InputError(FileLoc{options.manifest, 0},
                     std::to_string(summary.count(Status::kFailed) + summary.count(Status::kBusy)) +
                         " of " + std::to_string(summary.sessions.size()) + " sessions of shard " +
                         batchOptions.shard.str() +
                         " have no books yet; run the same command again once they are fixed");
  }
}

}  // namespace

void addBatchCommand(CLI::App& app) {
  auto options = std::make_shared<BatchCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "batch",
      "Make the books of every session a manifest names (or one shard of them), each in "
      "OUT/<log's name>/ as `book` makes them; finished sessions are skipped");
  command->add_option("MANIFEST", options->manifest, "the sessions (TOML)")->required();
  command->add_option("-o,--output", options->output, "folder for the sessions' books")->required();
  command->add_option("--shard", options->shard,
                      "I/N: make only shard I of N (default: from SLURM_ARRAY_TASK_ID or "
                      "JOB_COMPLETION_INDEX, else every session)");
  command->add_option("--shards", options->shards,
                      "the number of shards, for JOB_COMPLETION_INDEX (default: the manifest's)");
  command->add_option("--jobs", options->jobs, "threads per session (default: every core)");
  command->callback([options] { runBatchCommand(*options); });
}

void addGalleryCommand(CLI::App& app) {
  auto folder = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand(
      "gallery",
      "Write OUT/index.html, the library of every session's books under OUT (after "
      "every shard of a batch)");
  command->add_option("OUT", *folder, "the batch's output folder")->required();
  command->callback([folder] {
    const batch::LibrarySummary summary = batch::writeLibrary(*folder);
    for (const auto& warning : summary.warnings)
      std::fprintf(stderr, "gamecomic: warning: %s\n", terminalSafe(warning).c_str());
    std::printf("%d session%s, %d book%s: the library is %s/index.html\n", summary.sessions,
                summary.sessions == 1 ? "" : "s", summary.books, summary.books == 1 ? "" : "s",
                terminalSafe(*folder).c_str());
  });
}

}  // namespace gamecomic::cli
