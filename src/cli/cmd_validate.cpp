// gamecomic validate LOG: checks a session log and prints a summary of what it holds.
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "log/reader.h"
#include "log/summary.h"

namespace gamecomic::cli {

void addValidateCommand(CLI::App& app) {
  auto logPath = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand("validate", "Check a session log and summarize it");
  command->add_option("LOG", *logPath, "session log (XML)")->required();
  command->callback([logPath] {
    const Session session = readSession(*logPath);
    std::fputs(summarizeSession(session).c_str(), stdout);
  });
}

}  // namespace gamecomic::cli
