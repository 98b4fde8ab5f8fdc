// Where tests find the source tree, the program and a scratch folder of their own.
#pragma once

#include <filesystem>
#include <string>

namespace gamecomic::testing {

std::filesystem::path sourceDir();
std::filesystem::path program();
// A new empty folder under the build tree, removed and recreated on each call with that name.
std::filesystem::path scratchDir(const std::string& name);

struct CommandResult {
  int status = 0;
  std::string output;  // stdout and stderr together
};
// Runs a shell command line and captures what it prints.
CommandResult runCommand(const std::string& command);
// Runs the program with arguments (a shell-quoted string) and captures what it prints.
CommandResult runProgram(const std::string& arguments);

}  // namespace gamecomic::testing
