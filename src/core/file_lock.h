// An exclusive lock named by a file, for one run at a time on a folder: held for as long as the
// FileLock lives, and let go by the system when the process ends, however it ends. The file says
// which process on which host holds it, for the message of a run that finds it held, and is
// removed when the lock is let go.
//
//   const FileLock lock(output / ".gamecomic.lock");
//   if (!lock.held()) throw InputError(..., lock.holder() + " is writing here");
#pragma once

#include <filesystem>
#include <string>

namespace gamecomic {

class FileLock {
 public:
  // Never waits. Throws InputError naming the file when it cannot be made.
  explicit FileLock(const std::filesystem::path& path);
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

  bool held() const { return held_; }
  // Who holds it, as they wrote it: "process 123 on node7".
  std::string holder() const;

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  bool held_ = false;
};

}  // namespace gamecomic
