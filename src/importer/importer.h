// The importer: a Doom demo played in a real engine, turned into a session log. The engine
// (engine/README.md) runs as a process of its own and streams its trace (docs/formats/trace.md);
// the importer maps the trace's things, players, events and moving sectors to the log's
// entities, changes and events (docs/formats/import.md).
//
//   const Demo demo = readDemo("run.lmp");
//   const world::Wad wad = world::Wad::open("freedoom2.wad");
//   ImportResult result = importDemo(demo, wad, "freedoom2.wad", findEngine(programDir));
//   writeSessionFile(result.session, "session.xml");
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "artifacts/truth.h"
#include "importer/demo.h"
#include "log/session.h"
#include "world/wad.h"

namespace gamecomic::importer {

// What the engine counted for one player when the session ended.
struct EngineCounts {
  int slot = 0;  // 0..3: Doom's player number less one
  int kills = 0;
  int items = 0;
  int secrets = 0;
  std::array<int, kMaxPlayers> frags{};
};

struct ImportResult {
  Session session;
  std::vector<KeyBeat> truth;  // in tick order
  // Why the session ends: "demo" (its input ran out), "exit" (the level was finished) or
  // "restart" (the level began again, as it does after a death in a single-player game).
  std::string ending;
  int tics = 0;                      // tics played on the map
  std::vector<EngineCounts> engine;  // per player in the game; empty after a restart
  std::vector<int> logKills;         // per player: the kills the log credits as the engine does
};

// Plays the demo and maps what happened. wadLabel is what the log's <world wad=…> records.
// progress, when set, is called with (tics done, tics in all) now and then. A demo the engine
// cannot play is an InputError naming the demo, with the engine's words.
ImportResult importDemo(const Demo& demo, const world::Wad& wad,
                        const std::filesystem::path& wadPath, const std::string& wadLabel,
                        const std::filesystem::path& engine,
                        const std::function<void(int, int)>& progress = {});

}  // namespace gamecomic::importer
