#include "core/atomic_file.h"

#include <signal.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/error.h"
#include "core/text.h"

namespace gamecomic {
namespace {

// This machine's name as temporary files carry it, so that a folder shared between machines
// is swept only of this machine's leftovers.
const std::string& hostTag() {
  static const std::string tag = [] {
    char host[256] = "";
    ::gethostname(host, sizeof host - 1);
    std::string name;
    for (const char* c = host; *c; ++c) {
      const bool plain = std::isalnum(static_cast<unsigned char>(*c)) || *c == '-';
      name += plain ? *c : '_';
    }
    return name.empty() ? std::string("host") : name;
  }();
  return tag;
}

// Removes, once per folder and process, the temporary files that processes of this machine
// left behind when they were killed (NAME.tmp.HOST.PID.N whose PID runs no more).
void sweepLeftovers(const std::filesystem::path& folder) {
  static std::mutex mutex;
  static std::set<std::filesystem::path> swept;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (!swept.insert(folder).second) return;
  }
  const std::string marker = ".tmp." + hostTag() + ".";
  std::error_code error;
  for (std::filesystem::directory_iterator it(folder.empty() ? "." : folder, error), end;
       !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    const size_t at = name.rfind(marker);
    if (at == std::string::npos) continue;
    const std::string rest = name.substr(at + marker.size());
    const size_t dot = rest.find('.');
    const auto pid = parseInteger(rest.substr(0, dot));
    if (dot == std::string::npos || !pid || *pid <= 0 || *pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(*pid), 0) == 0 || errno != ESRCH) continue;  // still running
    std::error_code ignored;
    std::filesystem::remove(it->path(), ignored);
  }
}

std::filesystem::path temporaryNameFor(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  sweepLeftovers(target.parent_path());
  std::ostringstream name;
  name << target.filename().string() << ".tmp." << hostTag() << "." << ::getpid() << "."
       << counter++;
  return target.parent_path() / name.str();
}

// A file that cannot be written is the user's to fix (a folder that does not exist, no
// permission, a full disk): an input error naming the file, exit status 1.
[[noreturn]] void cannotWrite(const std::filesystem::path& target, int error) {
  if (error == 0) {
    // A stream that failed without saying why: most often the disk is full.
    struct statvfs space {};
    const std::filesystem::path folder =
        target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path();
    if (::statvfs(folder.c_str(), &space) == 0 && space.f_bavail == 0) error = ENOSPC;
  }
  throw InputError({target.string(), 0}, std::string("cannot be written (") +
                                             (error ? std::strerror(error) : "write error") + ")");
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path target)
    : target_(std::move(target)), temp_(temporaryNameFor(target_)) {
  errno = 0;
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) cannotWrite(target_, errno);
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ignored;
  std::filesystem::remove(temp_, ignored);
}

void AtomicFile::commit() {
  if (out_.is_open()) {
    errno = 0;
    out_.flush();
    if (!out_) cannotWrite(target_, errno);
    out_.close();
    if (!out_) cannotWrite(target_, errno);
  }
  std::error_code error;
  std::filesystem::rename(temp_, target_, error);
  if (error) throw InputError({target_.string(), 0}, "cannot be written (" + error.message() + ")");
  committed_ = true;
}

void writeFileAtomically(const std::filesystem::path& target, std::string_view content) {
  AtomicFile file(target);
  file.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  file.commit();
}

std::string readWholeFile(const std::filesystem::path& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw InputError({path.string(), 0}, "is a directory, not a file");
  }
  // A device or a pipe could be read for ever: only files are read.
  if (std::filesystem::exists(path, error) && !std::filesystem::is_regular_file(path, error))
    throw InputError({path.string(), 0}, "is not a regular file (a device, a pipe or a socket)");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError({path.string(), 0},
                     std::string("cannot open file") +
                         (errno ? std::string(" (") + std::strerror(errno) + ")" : ""));
  }
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) throw InputError({path.string(), 0}, "cannot read file");
  return content.str();
}

void replaceFolder(const std::filesystem::path& made, const std::filesystem::path& target) {
  const auto old = target.parent_path() / ("." + target.filename().string() + ".old");
  std::filesystem::remove_all(old);
  if (std::filesystem::exists(target)) std::filesystem::rename(target, old);
  std::filesystem::rename(made, target);
  std::filesystem::remove_all(old);
}

}  // namespace gamecomic
