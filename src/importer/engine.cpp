// Running the engine as a process with its trace on a pipe (see engine.h).
#include "importer/engine.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"

extern char** environ;

namespace gamecomic::importer {
namespace {

constexpr int kTraceDescriptor = 3;  // the engine's end of the pipe, as -gctrace names it

std::filesystem::path makeScratchFolder() {
  std::string pattern =
      (std::filesystem::temp_directory_path() / "gamecomic-import-XXXXXX").string();
  if (!mkdtemp(pattern.data()))
    throw std::runtime_error(fmt::format("cannot make a scratch folder: {}", std::strerror(errno)));
  return pattern;
}

}  // namespace

std::filesystem::path findEngine(const std::filesystem::path& programDir) {
  if (const char* named = std::getenv("GAMECOMIC_ENGINE"); named && *named) {
    if (access(named, X_OK) != 0)
      throw InputError(FileLoc{named, 0}, "GAMECOMIC_ENGINE names no program that can be run");
    return named;
  }
  const std::filesystem::path candidates[] = {
      programDir / "libexec" / kEngineName,
      programDir / GAMECOMIC_LIBEXEC_FROM_PROGRAM / kEngineName};
  for (const auto& candidate : candidates) {
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  throw InputError(FileLoc{candidates[0].string(), 0},
                   "the Doom engine that plays demos is not built: ./run.sh build builds it "
                   "(engine/README.md)");
}

EngineProcess::EngineProcess(const std::filesystem::path& engine, const std::filesystem::path& iwad,
                             const Demo& demo)
    : scratch_(makeScratchFolder()) {
  // The demo goes in under a name of its own: the engine adds a demo file as a lump named
  // after it, which must not shadow a lump of the WAD.
  const std::filesystem::path demoCopy = scratch_ / "gcdemo.lmp";
  writeFileAtomically(demoCopy, std::string(demo.bytes.begin(), demo.bytes.end()));
  std::filesystem::create_directories(scratch_ / "home");
  const std::string messages = (scratch_ / "engine.log").string();

  int pipeEnds[2];
  if (pipe2(pipeEnds, O_CLOEXEC) != 0)
    throw std::runtime_error(fmt::format("cannot make a pipe: {}", std::strerror(errno)));
  if (pipeEnds[1] == kTraceDescriptor) {
    // dup2 onto itself would keep close-on-exec: move it out of the way first.
    const int moved = fcntl(pipeEnds[1], F_DUPFD_CLOEXEC, kTraceDescriptor + 1);
    close(pipeEnds[1]);
    pipeEnds[1] = moved;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, messages.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0600);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawn_file_actions_adddup2(&actions, pipeEnds[1], kTraceDescriptor);

  std::vector<std::string> arguments = {
      engine.string(), "-iwad",           iwad.string(), "-nogui",
      "-nodraw",       "-nosound",        "-nomusic",    "-nosfx",
      "-timedemo",     demoCopy.string(), "-gctrace",    std::to_string(kTraceDescriptor)};
  // A game of players 1 and 3, say, is a network game too (the engine guesses it from player 2).
  if (demo.multiplayer()) arguments.emplace_back("-netdemo");
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  // Its settings and saves go to the scratch folder; it draws and plays nothing.
  std::vector<std::string> environment = {"HOME=" + (scratch_ / "home").string(),
                                          "XDG_DATA_HOME=" + (scratch_ / "home").string(),
                                          "SDL_VIDEODRIVER=dummy", "SDL_AUDIODRIVER=dummy"};
  for (char** variable = environ; *variable; ++variable) {
    const std::string_view text(*variable);
    if (!text.starts_with("HOME=") && !text.starts_with("XDG_DATA_HOME=") &&
        !text.starts_with("SDL_VIDEODRIVER=") && !text.starts_with("SDL_AUDIODRIVER="))
      environment.emplace_back(text);
  }
  std::vector<char*> envp;
  for (std::string& variable : environment) envp.push_back(variable.data());
  envp.push_back(nullptr);

  const int status =
      posix_spawn(&pid_, engine.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  close(pipeEnds[1]);
  if (status != 0) {
    close(pipeEnds[0]);
    pid_ = -1;
    std::filesystem::remove_all(scratch_);
    throw std::runtime_error(
        fmt::format("cannot run the engine {}: {}", engine.string(), std::strerror(status)));
  }
  trace_ = fdopen(pipeEnds[0], "r");
}

EngineProcess::~EngineProcess() {
  stop();
  if (trace_) std::fclose(trace_);
  std::free(buffer_);
  std::error_code ignored;
  std::filesystem::remove_all(scratch_, ignored);
}

bool EngineProcess::nextLine(std::string& line) {
  const ssize_t length = getline(&buffer_, &capacity_, trace_);
  if (length < 0) return false;
  line.assign(buffer_, static_cast<size_t>(length));
  if (!line.empty() && line.back() == '\n') line.pop_back();
  return true;
}

void EngineProcess::stop() {
  if (pid_ < 0) return;
  // Closing our end first lets an engine that still writes end on a broken pipe.
  if (trace_) {
    std::fclose(trace_);
    trace_ = nullptr;
  }
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == 0) {
    kill(pid_, SIGTERM);
    waitpid(pid_, &status, 0);
  }
  pid_ = -1;
}

std::string EngineProcess::lastMessage() const {
  std::ifstream in(scratch_ / "engine.log");
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  return last;
}

}  // namespace gamecomic::importer
