#include "core/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/error.h"
#include "core/interrupt.h"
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

// NAME.tmp.HOST.PID.RANDOM: the host and the process for the sweep, the rest unguessable.
std::filesystem::path temporaryNameFor(const std::filesystem::path& target) {
  static std::mutex mutex;
  static std::random_device device;
  uint64_t unguessable = 0;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    unguessable = uint64_t{device()} << 32 | device();
  }
  char random[17];
  std::snprintf(random, sizeof random, "%016llx", static_cast<unsigned long long>(unguessable));
  return target.parent_path() / (target.filename().string() + ".tmp." + hostTag() + "." +
                                 std::to_string(::getpid()) + "." + random);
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

// A new file under a fresh unguessable name beside the target, never opened through a link.
int createTemporary(const std::filesystem::path& target, std::filesystem::path& temp) {
  throwIfInterrupted();  // a run asked to stop writes nothing more
  sweepLeftovers(target.parent_path());
  for (int attempt = 0; attempt < 100; ++attempt) {
    temp = temporaryNameFor(target);
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0) return fd;
    if (errno != EEXIST) cannotWrite(target, errno);
  }
  cannotWrite(target, EEXIST);
}

}  // namespace

// An output stream buffer over a file descriptor, which it closes.
class DescriptorBuffer : public std::streambuf {
 public:
  explicit DescriptorBuffer(int fd) : fd_(fd) { setp(bytes_, bytes_ + sizeof bytes_); }
  ~DescriptorBuffer() override { close(); }
  // Writes what is buffered and closes; false (and error() says why) when either fails.
  bool close() {
    if (fd_ < 0) return error_ == 0;
    const bool drained = drain();
    if (::close(fd_) != 0 && drained) error_ = errno;
    fd_ = -1;
    return error_ == 0;
  }
  bool isOpen() const { return fd_ >= 0; }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    for (const char* from = pbase(); from < pptr();) {
      const ssize_t written = ::write(fd_, from, static_cast<size_t>(pptr() - from));
      if (written < 0 && errno == EINTR) continue;
      if (written <= 0) {
        error_ = written < 0 ? errno : ENOSPC;
        return false;
      }
      from += written;
    }
    setp(bytes_, bytes_ + sizeof bytes_);
    return true;
  }

  int fd_;
  int error_ = 0;
  char bytes_[1 << 16];
};

AtomicFile::AtomicFile(std::filesystem::path target)
    : target_(std::move(target)),
      buffer_(std::make_unique<DescriptorBuffer>(createTemporary(target_, temp_))),
      out_(buffer_.get()) {}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  buffer_->close();
  std::error_code ignored;
  std::filesystem::remove(temp_, ignored);
}

void AtomicFile::commit() {
  throwIfInterrupted();  // nor does it put anything more in place
  if (buffer_->isOpen()) {
    out_.flush();
    if (!buffer_->close() || !out_) cannotWrite(target_, buffer_->error());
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
