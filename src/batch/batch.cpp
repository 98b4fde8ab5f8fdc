#include "batch/batch.h"

#include <algorithm>
#include <chrono>
#include <new>

#include "artifacts/books_record.h"
#include "core/atomic_file.h"
#include "core/file_lock.h"
#include "core/hash.h"
#include "core/interrupt.h"
#include "core/output_paths.h"
#include "core/style_sheet.h"
#include "core/text.h"
#include "core/version.h"
#include "pipeline/pipeline.h"
#include "publish/publish.h"
#include "render/gl_context.h"

namespace gamecomic::batch {
namespace {

namespace fs = std::filesystem;
using Status = SessionOutcome::Status;

std::string markerText(const std::string& digest) {
  return "gamecomic-batch 1\ninputs " + digest + "\n";
}

// Done: its marker says these inputs, and every file its books.xml links is still there (a
// PDF deleted by hand is made again).
bool isDone(const fs::path& folder, const std::string& digest) {
  std::error_code error;
  if (!fs::is_regular_file(folder / kDoneMarker, error)) return false;
  try {
    if (readWholeFile(folder / kDoneMarker) != markerText(digest)) return false;
    const BooksRecord record = readBooksRecord(folder / "books.xml");
    for (const BooksRecord::Made& book : record.books) {
      for (const std::string* file :
           {&book.reader, &book.thumbnail, &book.pdf, &book.coverPdf, &book.cbz}) {
        if (!file->empty() && !fs::is_regular_file(folder / *file, error)) return false;
      }
    }
    return true;
  } catch (const InputError&) {
    return false;
  }
}

pipeline::BookRequest requestFor(const ManifestSession& session, const BatchOptions& options,
                                 const fs::path& output) {
  pipeline::BookRequest request;
  request.log = session.log;
  request.povs = session.povs;
  request.levels = session.levels;
  request.styleSheet = session.styleSheet;
  request.formats = session.formats;
  request.cacheDir = options.cacheDir;
  request.jobs = options.jobs;
  request.seed = session.seed;
  request.report = session.report;
  request.truth = session.truth;
  request.date = session.date;
  request.anyWad = session.anyWad;
  request.output = output;
  return request;
}

// Beside the target, so that the paths the stage files hold relative to themselves are the same.
fs::path partialFolder(const ManifestSession& session, const fs::path& output) {
  return output / ("." + session.folder + ".partial");
}

// Before any work: a session's folder is replaced whole, so it must be one a batch made, and no
// input of the session may lie inside it or the folders made beside it.
void checkSessionFolder(const ManifestSession& session, const fs::path& output) {
  const fs::path target = output / session.folder;
  std::error_code error;
  const bool styleFile = fs::is_regular_file(session.styleSheet, error);
  refuseInputsInside(
      {{"the session log", session.log},
       {"the truth file", session.truth},
       {"the style sheet", styleFile ? fs::path(session.styleSheet) : fs::path()}},
      {target, partialFolder(session, output), output / ("." + session.folder + ".old")});
  refuseLinksWithin(output, ".locks");
  if (fs::exists(fs::symlink_status(target, error)) &&
      !fs::is_regular_file(target / kDoneMarker, error)) {
    throw InputError({target.string(), 0},
                     std::string("was not made by gamecomic batch (it holds no ") + kDoneMarker +
                         "), and a session's folder is replaced whole; move it away or give "
                         "another -o");
  }
}

void makeSession(const ManifestSession& session, const BatchOptions& options,
                 const std::string& digest, SessionOutcome& outcome) {
  const fs::path target = options.output / session.folder;
  const fs::path partial = partialFolder(session, options.output);
  fs::remove_all(partial);
  pipeline::BookSummary made;
  try {
    made = pipeline::makeBooks(requestFor(session, options, partial));
    writeFileAtomically(partial / kDoneMarker, markerText(digest));
    replaceFolder(partial, target);
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(partial, ignored);  // while the lock is still held
    throw;
  }
  outcome.books = static_cast<int>(made.books.size());
  for (const auto& book : made.books) outcome.pages += book.pages;
  outcome.warnings = made.warnings;
}

}  // namespace

int BatchSummary::count(SessionOutcome::Status status) const {
  return static_cast<int>(std::count_if(sessions.begin(), sessions.end(),
                                        [&](const auto& one) { return one.status == status; }));
}

bool BatchSummary::allSucceeded() const {
  return count(Status::kMade) + count(Status::kSkipped) == static_cast<int>(sessions.size());
}

std::string inputDigest(const ManifestSession& session) {
  ContentHash hash;
  hash.add("gamecomic-batch").add(kVersion);
  hash.add(readWholeFile(session.log));
  hash.add(session.truth.empty() ? std::string() : readWholeFile(session.truth));
  hash.add(session.styleSheet);
  // Every file of the style sheet's chain: a parent it extends changes the books too.
  const StyleSheet sheet = StyleSheet::load(session.styleSheet, {publish::dataDir() / "styles"});
  for (const std::string& file : sheet.files()) hash.add(readWholeFile(file));
  hash.add(join(session.povs, ",")).add(join(session.formats, ","));
  for (const int level : session.levels) hash.add(static_cast<uint64_t>(level));
  hash.add(session.date).add(session.seed).add(static_cast<uint64_t>(session.report));
  hash.add(static_cast<uint64_t>(session.anyWad));
  return hash.hex();
}

BatchSummary runBatch(const Manifest& manifest, const BatchOptions& options,
                      const std::function<void(const SessionOutcome&, size_t, size_t)>& onSession) {
  if (options.shard.count < 1 || options.shard.index < 0 ||
      options.shard.index >= options.shard.count)
    throw UsageError("shard " + options.shard.str() + " is not one of the batch's shards");
  fs::create_directories(options.output);
  const std::vector<size_t> mine = sessionsOfShard(options.shard, manifest.sessions.size());
  BatchSummary summary;
  for (const size_t place : mine) {
    const ManifestSession& session = manifest.sessions[place];
    SessionOutcome outcome;
    outcome.folder = session.folder;
    outcome.log = session.log.string();
    const auto start = std::chrono::steady_clock::now();
    try {
      checkSessionFolder(session, options.output);
      const std::string digest = inputDigest(session);
      const fs::path target = options.output / session.folder;
      if (isDone(target, digest)) {
        outcome.status = Status::kSkipped;
      } else {
        const FileLock lock(options.output / ".locks" / (session.folder + ".lock"));
        if (!lock.held()) {
          outcome.status = Status::kBusy;
          outcome.error = lock.holder() + " is making it now";
        } else if (isDone(target, digest)) {  // made while this run waited
          outcome.status = Status::kSkipped;
        } else {
          makeSession(session, options, digest, outcome);
        }
      }
    } catch (const render::GlUnavailableError&) {
      throw;  // no session of this batch can be made here
    } catch (const Interrupted&) {
      throw;  // the batch stops, its session's .partial removed
    } catch (const InputError& error) {
      outcome.status = Status::kFailed;
      outcome.error = error.what();
    } catch (const UsageError& error) {
      outcome.status = Status::kFailed;
      outcome.error = std::string(manifest.source) + ":" + std::to_string(session.loc.line) + ": " +
                      error.what();
    } catch (const std::bad_alloc&) {
      outcome.status = Status::kFailed;
      outcome.error = "out of memory";
    } catch (const fs::filesystem_error& error) {
      outcome.status = Status::kFailed;
      outcome.error = error.what();
    } catch (const std::exception& error) {
      outcome.status = Status::kFailed;
      outcome.error = std::string("internal error: ") + error.what();
    }
    outcome.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    summary.sessions.push_back(outcome);
    if (onSession) onSession(summary.sessions.back(), summary.sessions.size(), mine.size());
  }
  return summary;
}

}  // namespace gamecomic::batch
