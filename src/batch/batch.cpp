#include "batch/batch.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <new>

#include "core/atomic_file.h"
#include "core/hash.h"
#include "core/text.h"
#include "core/version.h"
#include "pipeline/pipeline.h"
#include "render/gl_context.h"

namespace gamecomic::batch {
namespace {

namespace fs = std::filesystem;
using Status = SessionOutcome::Status;

// An exclusive lock on OUT/.locks/<folder>.lock for as long as it lives; the system lets go of
// it when the process ends, however it ends.
class SessionLock {
 public:
  explicit SessionLock(const fs::path& path) : path_(path) {
    fs::create_directories(path.parent_path());
    // A lock file is removed by the run that held it; a run that opened it just before then
    // holds a file no longer there, so it tries again on the one that is.
    for (int attempt = 0; attempt < 100 && !held_; ++attempt) {
      if (fd_ >= 0) ::close(fd_);
      fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
      if (fd_ < 0) {
        throw InputError(FileLoc{path.string(), 0},
                         std::string("cannot open the lock: ") + std::strerror(errno));
      }
      if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) return;  // someone holds it
      struct stat opened {};
      struct stat named {};
      held_ = ::fstat(fd_, &opened) == 0 && ::stat(path.c_str(), &named) == 0 &&
              opened.st_ino == named.st_ino && opened.st_dev == named.st_dev;
    }
    if (!held_) return;
    char host[256] = "";
    ::gethostname(host, sizeof host - 1);
    const std::string who = "process " + std::to_string(::getpid()) + " on " + host + "\n";
    if (::ftruncate(fd_, 0) == 0) {
      const ssize_t written = ::pwrite(fd_, who.data(), who.size(), 0);
      (void)written;  // only for the message of a run that finds it held
    }
  }
  ~SessionLock() {
    if (held_) ::unlink(path_.c_str());
    if (fd_ >= 0) ::close(fd_);
  }
  SessionLock(const SessionLock&) = delete;
  SessionLock& operator=(const SessionLock&) = delete;

  bool held() const { return held_; }
  // Who holds it, as they wrote it.
  std::string holder() const {
    char text[300] = "";
    const ssize_t got = ::pread(fd_, text, sizeof text - 1, 0);
    std::string who(text, got > 0 ? static_cast<size_t>(got) : 0);
    while (!who.empty() && who.back() == '\n') who.pop_back();
    return who.empty() ? "another run" : who;
  }

 private:
  fs::path path_;
  int fd_ = -1;
  bool held_ = false;
};

std::string markerText(const std::string& digest) {
  return "gamecomic-batch 1\ninputs " + digest + "\n";
}

bool isDone(const fs::path& folder, const std::string& digest) {
  std::error_code error;
  if (!fs::is_regular_file(folder / kDoneMarker, error)) return false;
  try {
    return readWholeFile(folder / kDoneMarker) == markerText(digest);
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
  request.output = output;
  return request;
}

// The finished folder takes the place of the old one, whole: no page of an older book survives.
void moveIntoPlace(const fs::path& partial, const fs::path& target) {
  const fs::path old = target.parent_path() / ("." + target.filename().string() + ".old");
  fs::remove_all(old);
  if (fs::exists(target)) fs::rename(target, old);
  fs::rename(partial, target);
  fs::remove_all(old);
}

void makeSession(const ManifestSession& session, const BatchOptions& options,
                 const std::string& digest, SessionOutcome& outcome) {
  const fs::path target = options.output / session.folder;
  // Beside the target, so that the paths the stage files hold relative to themselves are the same.
  const fs::path partial = options.output / ("." + session.folder + ".partial");
  fs::remove_all(partial);
  pipeline::BookSummary made;
  try {
    made = pipeline::makeBooks(requestFor(session, options, partial));
    writeFileAtomically(partial / kDoneMarker, markerText(digest));
    moveIntoPlace(partial, target);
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
  std::error_code error;
  if (fs::is_regular_file(session.styleSheet, error)) hash.add(readWholeFile(session.styleSheet));
  hash.add(join(session.povs, ",")).add(join(session.formats, ","));
  for (const int level : session.levels) hash.add(static_cast<uint64_t>(level));
  hash.add(session.date).add(session.seed).add(static_cast<uint64_t>(session.report));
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
      const std::string digest = inputDigest(session);
      const fs::path target = options.output / session.folder;
      if (isDone(target, digest)) {
        outcome.status = Status::kSkipped;
      } else {
        const SessionLock lock(options.output / ".locks" / (session.folder + ".lock"));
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
