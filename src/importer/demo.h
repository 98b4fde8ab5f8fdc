// Doom demos (.lmp): the header of a vanilla demo and the checks made before an engine plays it.
//
// A vanilla demo is a header (the version, skill, episode, map, mode and the players in the
// game) and then, tic by tic, each player's input, ended by the byte 0x80. A demo of another
// format (Boom, MBF and the ports after them), a truncated demo or a demo for a map its WAD
// lacks is an InputError naming the demo.
//
//   const Demo demo = readDemo("run.lmp");
//   demo.players;  // 1..4
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "world/wad.h"

namespace gamecomic::importer {

inline constexpr int kMaxPlayers = 4;

struct Demo {
  std::string source;  // the file, for messages
  int version = 0;     // 109 (Doom 1.9) or 111 (Doom 1.91 "longtics")
  int skill = 0;       // 0..4 (Doom's sk_baby .. sk_nightmare)
  int episode = 1;
  int map = 1;
  bool deathmatch = false;
  bool respawn = false;
  bool fast = false;
  bool noMonsters = false;
  int consolePlayer = 0;
  std::array<bool, kMaxPlayers> inGame{};
  int tics = 0;  // tics of input before the end marker
  std::vector<uint8_t> bytes;

  int players() const;
  bool multiplayer() const { return players() > 1; }
  // The map's lump name in this WAD: MAPxx in a WAD with MAP01 (Doom II), ExMy otherwise.
  std::string mapName(const world::Wad& wad) const;
};

// Reads and checks a demo: missing, too short, of a format a vanilla engine cannot play, with no
// player, or truncated (no end marker after the last whole tic) is an InputError.
Demo readDemo(const std::filesystem::path& path);
Demo parseDemo(std::vector<uint8_t> bytes, const std::string& source);

// The demo's map must be in the WAD, which must be an IWAD (the engine plays IWADs).
void requirePlayableIn(const Demo& demo, const world::Wad& wad);

}  // namespace gamecomic::importer
