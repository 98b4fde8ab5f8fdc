// Writing output files so that no half-written file is ever left under its final name.
//
// Content goes to a temporary file next to the target, which is renamed over the target on
// commit(). If the writer is destroyed without commit() (an exception, a crash of the stage),
// the temporary file is removed. The temporary file is made new (O_EXCL, never through a
// symbolic link) under a name no other process can guess, so a link planted in a shared
// folder cannot send the content elsewhere.
#pragma once

#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>

namespace gamecomic {

class DescriptorBuffer;

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // The stream to write to. REQUIRES: commit() has not been called.
  std::ostream& stream() { return out_; }
  // The temporary path, for libraries that write files themselves (Cairo, libzip).
  const std::filesystem::path& tempPath() const { return temp_; }
  // Flushes, closes and renames onto the target. Throws std::runtime_error on I/O failure.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::unique_ptr<DescriptorBuffer> buffer_;
  std::ostream out_;
  bool committed_ = false;
};

// Writes the whole content atomically. Throws std::runtime_error on I/O failure.
void writeFileAtomically(const std::filesystem::path& target, std::string_view content);

// Puts the folder `made` in the place of `target`, whole: the old target, when there is one, is
// moved aside and removed, so nothing of it survives beside what was made. `made` must be on
// the same file system, best beside target.
void replaceFolder(const std::filesystem::path& made, const std::filesystem::path& target);

// Reads a whole file. Throws InputError naming the file if it cannot be read.
std::string readWholeFile(const std::filesystem::path& path);

}  // namespace gamecomic
