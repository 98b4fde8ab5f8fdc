#include "support/test_paths.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>

namespace gamecomic::testing {

std::filesystem::path sourceDir() { return GAMECOMIC_SOURCE_DIR; }
std::filesystem::path program() { return GAMECOMIC_BINARY; }

std::filesystem::path scratchDir(const std::string& name) {
  const auto dir = std::filesystem::path(GAMECOMIC_BINARY).parent_path() / "test-scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

CommandResult runCommand(const std::string& command) {
  CommandResult result;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return {127, "cannot start " + command};
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

CommandResult runProgram(const std::string& arguments) {
  return runCommand("'" + program().string() + "' " + arguments);
}

}  // namespace gamecomic::testing
