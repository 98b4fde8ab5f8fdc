// Scenarios: what the simulator plays. A scenario names the map, the players and their ways,
// how long, the seed, and lines the players must say (samples/scenarios/*.toml).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"

namespace gamecomic::sim {

enum class Mode { kCoop, kDeathmatch };
enum class Personality { kCautious, kSteady, kReckless };

struct PlayerSpec {
  std::string id;      // "green"
  std::string name;    // "Green"
  std::string color;   // a name of playerColors() (log/player_colors.h): green, blue …
  double skill = 0.6;  // 0 (poor aim, slow to react) .. 1 (sharp)
  Personality personality = Personality::kSteady;
};

// A line a player says, at a time or when it first meets the one it talks to.
struct ScriptedLine {
  std::string speaker;  // player id
  std::string to;       // player id, may be empty
  std::string text;
  std::optional<double> atSeconds;  // unset: when speaker and addressee first meet
};

// A pickup the scenario adds to the map's own, say a power-up where the map has none.
struct PlacedItem {
  std::string kind;  // a pickup's thing kind: "invulnerability", "shotgun" …
  double x = 0, y = 0;
  FileLoc loc;  // for the message when the spot is not on the map
};

struct Scenario {
  std::string source;  // the file it came from, or "command line"
  std::filesystem::path wad =
      "freedoom2.wad";  // a path, or a file name looked up in the WAD folders
  std::string map = "MAP01";
  Mode mode = Mode::kCoop;
  int skill = 3;  // Doom's skill 1..5: which things appear
  bool monsters = true;
  double seconds = 160;
  uint64_t seed = 1;
  std::string date;  // when it is said to be played, YYYY-MM-DD[Thh:mm:ss]; empty: unknown
  std::vector<PlayerSpec> players;
  std::vector<ScriptedLine> lines;
  std::vector<PlacedItem> items;
  FileLoc wadLoc;  // where the scenario names the WAD and the map, for messages
  FileLoc mapLoc;
};

// The default players for ids, with names from the ids: an id that names a colour ("blue") is
// drawn in it, the others green, blue, brown and red in turn.
std::vector<PlayerSpec> defaultPlayers(const std::vector<std::string>& ids);

// Reads a scenario file; unknown keys, bad values and players or lines that do not fit are
// InputErrors with their line. The map is checked later, against the WAD.
Scenario readScenario(const std::filesystem::path& path);
// The same from text; name is used in messages and to find a WAD named relative to it.
Scenario parseScenario(const std::string& text, const std::string& name);

const char* modeName(Mode mode);

}  // namespace gamecomic::sim
