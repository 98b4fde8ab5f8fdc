// The importer stays in sync with the game: every player's position in the log is where
// dsda-doom, another engine playing the same demo, puts it (its -export_ghost file), each tic.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "importer/demo.h"
#include "importer/engine.h"
#include "importer/importer.h"
#include "importer/scripted_demo.h"
#include "log/replay.h"
#include "support/test_paths.h"
#include "world/wad.h"

namespace importer = gamecomic::importer;
namespace world = gamecomic::world;
using gamecomic::testing::runCommand;
using gamecomic::testing::scratchDir;

namespace {

constexpr const char* kDsdaDoom = "/usr/games/dsda-doom";  // Debian's dsda-doom package

// One frame of a dsda-doom ghost file (version 2): a player's body at the end of a tic.
struct GhostFrame {
  int32_t x, y, z;  // fixed point, 16 bits of fraction
  uint32_t angle;
  int32_t sprite, frame, map, episode, tic;
};

struct Ghost {
  int players = 0;
  std::vector<GhostFrame> frames;  // per tic, one for each player in the game, in order
};

Ghost readGhost(const std::filesystem::path& path) {
  const std::string bytes = gamecomic::readWholeFile(path);
  Ghost ghost;
  int32_t version = 0;
  REQUIRE(bytes.size() >= 8);
  std::memcpy(&version, bytes.data(), 4);
  std::memcpy(&ghost.players, bytes.data() + 4, 4);
  REQUIRE(version == 2);
  REQUIRE((bytes.size() - 8) % sizeof(GhostFrame) == 0);
  ghost.frames.resize((bytes.size() - 8) / sizeof(GhostFrame));
  std::memcpy(ghost.frames.data(), bytes.data() + 8, bytes.size() - 8);
  return ghost;
}

// Plays the demo in dsda-doom and in our engine; the largest distance on any axis between a
// player's position in the log and in dsda-doom's ghost, over every tic of the map.
double worstDistance(const std::filesystem::path& demoPath, const char* wadPath,
                     const std::filesystem::path& dir) {
  const auto ghostPath = dir / demoPath.stem();
  const auto played =
      runCommand("HOME='" + dir.string() + "' SDL_VIDEODRIVER=dummy SDL_AUDIODRIVER=dummy " +
                 kDsdaDoom + " -iwad " + wadPath + " -nodraw -nosound -nomusic -fastdemo '" +
                 demoPath.string() + "' -export_ghost '" + ghostPath.string() + "'");
  INFO(played.output);
  REQUIRE(played.status == 0);
  const Ghost ghost = readGhost(ghostPath.string() + ".gst");

  const world::Wad wad = world::Wad::open(wadPath);
  const importer::Demo demo = importer::readDemo(demoPath);
  const importer::ImportResult result =
      importer::importDemo(demo, wad, wadPath, "freedoom.wad",
                           importer::findEngine(gamecomic::testing::program().parent_path()));
  const gamecomic::Session& session = result.session;
  const std::vector<std::string> players = session.playerIds();
  REQUIRE(static_cast<int>(players.size()) == ghost.players);
  // A player gets up again at the start of a tic: dsda-doom's ghost of the tic before shows
  // the new body already, the log the body at the end of that tic. Those frames are left out.
  std::set<std::pair<int, int>> reborn;  // (tic, entity)
  for (const auto& tick : session.ticks) {
    for (const auto& event : tick.events) {
      if (event.kind == "spawn") reborn.insert({tick.t - 1, event.a});
    }
  }
  const gamecomic::Replay replay(session);
  std::vector<gamecomic::EntityState> state;
  double worst = 0;
  int compared = 0;
  for (size_t i = 0; i < ghost.frames.size(); ++i) {
    const GhostFrame& frame = ghost.frames[i];
    if (frame.map != demo.map || frame.episode != demo.episode || frame.tic > result.tics) continue;
    const int entity = session.findEntity(players[i % players.size()]);
    if (reborn.count({frame.tic, entity})) continue;
    replay.stateAt(frame.tic, state);
    const auto& at = state[static_cast<size_t>(entity)];
    for (const auto& [logged, exact] :
         {std::pair{at.x, frame.x}, std::pair{at.y, frame.y}, std::pair{at.z, frame.z}})
      worst = std::max(worst, std::abs(logged - exact / 65536.0));
    ++compared;
  }
  CHECK(compared >= (result.tics - 1) * ghost.players - static_cast<int>(reborn.size()));
  return worst;
}

}  // namespace

TEST_CASE(
    "every player's position in an imported demo is dsda-doom's at every tic, within a unit") {
  REQUIRE(std::filesystem::exists(kDsdaDoom));
  const auto dir = scratchDir("importer-sync");
  // Freedoom's eight demos: freedoom2's on MAP15, MAP10, MAP02, MAP26, freedoom1's on E1M4,
  // E2M3, E3M3, E4M6.
  for (const char* wadPath : {world::kFreedoom2Path, world::kFreedoom1Path}) {
    const world::Wad wad = world::Wad::open(wadPath);
    for (const char* lump : {"DEMO1", "DEMO2", "DEMO3", "DEMO4"}) {
      INFO(wadPath << " " << lump);
      const auto bytes = wad.bytes(lump);
      const auto demoPath = dir / (std::filesystem::path(wadPath).stem().string() + lump + ".lmp");
      gamecomic::writeFileAtomically(demoPath, std::string(bytes.begin(), bytes.end()));
      CHECK(worstDistance(demoPath, wadPath, dir) <= 1.0);
    }
  }
}

TEST_CASE("every player of a cooperative and a deathmatch demo stays in sync with dsda-doom") {
  REQUIRE(std::filesystem::exists(kDsdaDoom));
  const auto dir = scratchDir("importer-sync-multiplayer");
  for (const auto& [players, deathmatch] : {std::pair{2, false}, std::pair{4, true}}) {
    INFO(players << " players, deathmatch " << deathmatch);
    const auto demoPath = dir / (deathmatch ? "deathmatch.lmp" : "coop.lmp");
    gamecomic::writeFileAtomically(demoPath,
                                   gamecomic::testing::scriptedDemo(players, deathmatch, 1400));
    CHECK(worstDistance(demoPath, world::kFreedoom2Path, dir) <= 1.0);
  }
}
