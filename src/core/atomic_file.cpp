#include "core/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "core/error.h"

namespace gamecomic {
namespace {

std::filesystem::path temporaryNameFor(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  std::ostringstream name;
  name << target.filename().string() << ".tmp." << ::getpid() << "." << counter++;
  return target.parent_path() / name.str();
}

// A file that cannot be written is the user's to fix (a folder that does not exist, no
// permission, a full disk): an input error naming the file, exit status 1.
[[noreturn]] void cannotWrite(const std::filesystem::path& target, int error) {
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
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path.string(), 0}, "cannot open file");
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
