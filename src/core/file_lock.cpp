#include "core/file_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"

namespace gamecomic {

FileLock::FileLock(const std::filesystem::path& path) : path_(path) {
  std::filesystem::create_directories(path.parent_path());
  // A lock file is removed by the run that held it; a run that opened it just before then
  // holds a file no longer there, so it tries again on the one that is.
  for (int attempt = 0; attempt < 100 && !held_; ++attempt) {
    if (fd_ >= 0) ::close(fd_);
    // Never through a link: a lock planted as a link to another file would truncate that file.
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK, 0644);
    if (fd_ < 0 && errno == ELOOP) {
      throw InputError(FileLoc{path.string(), 0},
                       "is a symbolic link; a lock is never opened through one (remove it)");
    }
    if (fd_ < 0) {
      throw InputError(FileLoc{path.string(), 0},
                       std::string("cannot open the lock: ") + std::strerror(errno));
    }
    struct stat opened {};
    if (::fstat(fd_, &opened) != 0 || !S_ISREG(opened.st_mode)) {
      ::close(fd_);
      throw InputError(FileLoc{path.string(), 0}, "is not a plain file; a lock is one (remove it)");
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) return;  // someone holds it
    struct stat named {};
    held_ = ::lstat(path.c_str(), &named) == 0 && opened.st_ino == named.st_ino &&
            opened.st_dev == named.st_dev;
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

FileLock::~FileLock() {
  if (held_) ::unlink(path_.c_str());
  if (fd_ >= 0) ::close(fd_);
}

std::string FileLock::holder() const {
  char text[300] = "";
  const ssize_t got = ::pread(fd_, text, sizeof text - 1, 0);
  std::string who(text, got > 0 ? static_cast<size_t>(got) : 0);
  while (!who.empty() && who.back() == '\n') who.pop_back();
  return who.empty() ? "another run" : who;
}

}  // namespace gamecomic
