// A batch: the books of many sessions, one shard of a manifest at a time, each session's books
// in OUT/<folder>/ exactly as `gamecomic book` writes them.
//
// A session is made in OUT/.<folder>.partial beside its place, under a lock, and moved into place
// whole once it is complete, with the digest of its inputs in OUT/<folder>/.gamecomic-batch
// (written last). A session whose folder holds the digest of the same inputs is skipped, so a task
// that was killed or preempted is simply run again. One session's failure is reported and the
// others go on.
//
//   const Manifest manifest = readManifest("sessions.toml");
//   BatchSummary summary = runBatch(manifest, {.output = "out", .shard = parseShard("1/2")});
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "batch/manifest.h"
#include "batch/shard.h"

namespace gamecomic::batch {

struct BatchOptions {
  std::filesystem::path output;
  Shard shard;
  int jobs = 0;                    // threads per session; 0: every core
  std::filesystem::path cacheDir;  // interaction scripts; empty: no cache
};

struct SessionOutcome {
  enum class Status { kMade, kSkipped, kBusy, kFailed };
  std::string folder;
  std::string log;
  Status status = Status::kMade;
  std::string error;  // kFailed: the message; kBusy: who holds it
  int books = 0;
  int pages = 0;
  double seconds = 0;  // wall time spent on it
  std::vector<std::string> warnings;
};

struct BatchSummary {
  std::vector<SessionOutcome> sessions;  // this shard's, in manifest order
  int count(SessionOutcome::Status status) const;
  bool allSucceeded() const;  // every session made or already done
};

// The name of the marker in each finished session's folder.
inline constexpr const char* kDoneMarker = ".gamecomic-batch";

// The digest of everything a session's books are made from (log, truth, style sheet file, its
// options, this program's version): 16 hex digits. Throws InputError when the log cannot be read.
std::string inputDigest(const ManifestSession& session);

// `onSession` hears of each session as it ends. Throws UsageError for options that make no
// batch and render::GlUnavailableError when this machine cannot render (every session would
// fail); a session's own bad input is its outcome, not an exception.
BatchSummary runBatch(
    const Manifest& manifest, const BatchOptions& options,
    const std::function<void(const SessionOutcome&, size_t done, size_t total)>& onSession = {});

}  // namespace gamecomic::batch
