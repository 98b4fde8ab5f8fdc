// gamecomic validate LOG: checks a session log and prints a summary of what it holds, with a
// warning for each kind of entity the renderer has no sprite for.
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "core/text.h"
#include "log/reader.h"
#include "log/summary.h"
#include "render/world_scene.h"

namespace gamecomic::cli {

void addValidateCommand(CLI::App& app) {
  auto logPath = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand("validate", "Check a session log and summarize it");
  command->add_option("LOG", *logPath, "session log (XML)")->required();
  command->callback([logPath] {
    const Session session = readSession(*logPath);
    std::fputs(summarizeSession(session).c_str(), stdout);
    // Each kind not drawn once, at the first entity of it, with how many there are.
    std::map<std::pair<std::string, std::string>, std::pair<const Entity*, int>> undrawn;
    for (const Entity& entity : session.entities) {
      if (render::drawnKind(entity)) continue;
      auto& [first, count] = undrawn[{entity.entityClass, entity.kind}];
      if (!first) first = &entity;
      ++count;
    }
    for (const auto& [kind, found] : undrawn) {
      const auto& [entity, count] = found;
      std::fprintf(stderr,
                   "gamecomic: warning: %s: the %s kind '%s' (%d of them) is not one this program "
                   "has a sprite for: it is drawn as a plain marker (docs/log-format.md lists the "
                   "kinds drawn)\n",
                   terminalSafe(session.locate(entity->loc).str()).c_str(),
                   terminalSafe(kind.first).c_str(), terminalSafe(kind.second).c_str(), count);
    }
  });
}

}  // namespace gamecomic::cli
