// Reading and checking vanilla Doom demos (see demo.h).
#include "importer/demo.h"

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/error.h"

namespace gamecomic::importer {
namespace {

constexpr uint8_t kDemoMarker = 0x80;
constexpr int kDoom19 = 109;
constexpr int kDoom191 = 111;  // longtics: the turn is two bytes

// What a version byte that no vanilla engine plays belongs to, for the message.
std::string formatOf(int version) {
  if (version >= 104 && version <= 108) return fmt::format("Doom 1.{}", version - 100);
  if (version == 110) return "a Doom 1.10 source port";
  if (version >= 200 && version <= 202) return "Boom";
  if (version == 203) return "MBF";
  if (version >= 210 && version <= 214) return "PrBoom+ (a Boom complevel)";
  if (version == 221) return "MBF21";
  if (version == 255) return "a newer port's extended format (UMAPINFO, DSDA-Doom)";
  return "an unknown format";
}

}  // namespace

int Demo::players() const {
  int count = 0;
  for (bool in : inGame) count += in ? 1 : 0;
  return count;
}

std::string Demo::mapName(const world::Wad& wad) const {
  if (wad.find("MAP01")) return fmt::format("MAP{:02d}", map);
  return fmt::format("E{}M{}", episode, map);
}

Demo parseDemo(std::vector<uint8_t> bytes, const std::string& source) {
  const FileLoc where{source, 0};
  Demo demo;
  demo.source = source;
  if (bytes.empty()) throw InputError(where, "an empty file, not a Doom demo");
  const int first = bytes[0];
  if (first <= 4) {
    throw InputError(where,
                     "a demo of Doom 1.0 to 1.2 (the old format, with no version), which "
                     "the engine cannot play: it plays vanilla Doom 1.9 demos (version "
                     "109, or 111 for longtics)");
  }
  if (first != kDoom19 && first != kDoom191) {
    throw InputError(where, fmt::format("a demo of {} (version {}), which the engine cannot "
                                        "play: it plays vanilla Doom 1.9 demos (version 109, "
                                        "or 111 for longtics)",
                                        formatOf(first), first));
  }
  if (bytes.size() < 13) throw InputError(where, "too short for a Doom demo's header");
  demo.version = first;
  demo.skill = bytes[1];
  demo.episode = bytes[2];
  demo.map = bytes[3];
  demo.deathmatch = bytes[4] != 0;
  demo.respawn = bytes[5] != 0;
  demo.fast = bytes[6] != 0;
  demo.noMonsters = bytes[7] != 0;
  demo.consolePlayer = bytes[8];
  size_t at = 9;
  for (int i = 0; i < kMaxPlayers; ++i) demo.inGame[static_cast<size_t>(i)] = bytes[at++] != 0;
  if (demo.skill > 4)
    throw InputError(where, fmt::format("skill {} is not Doom's (0 to 4)", demo.skill));
  if (demo.map < 1 || demo.map > 99 || demo.episode < 1 || demo.episode > 9)
    throw InputError(where,
                     fmt::format("episode {} map {} is no Doom map", demo.episode, demo.map));
  if (demo.players() == 0) throw InputError(where, "no player is in the game");
  if (demo.consolePlayer >= kMaxPlayers || !demo.inGame[static_cast<size_t>(demo.consolePlayer)])
    throw InputError(
        where, fmt::format("the recording player {} is not in the game", demo.consolePlayer + 1));
  // Each tic holds every player's input; the marker stands where the next tic would begin.
  const size_t ticBytes = static_cast<size_t>(demo.players()) * (demo.version == kDoom191 ? 5 : 4);
  while (true) {
    if (at >= bytes.size()) {
      throw InputError(where, fmt::format("truncated: the demo stops after {} tics without its end "
                                          "marker",
                                          demo.tics));
    }
    if (bytes[at] == kDemoMarker) break;
    if (at + ticBytes > bytes.size()) {
      throw InputError(where, fmt::format("truncated: tic {} is cut short and the end marker is "
                                          "missing",
                                          demo.tics + 1));
    }
    at += ticBytes;
    ++demo.tics;
  }
  demo.bytes = std::move(bytes);
  return demo;
}

Demo readDemo(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    throw InputError(FileLoc{path.string(), 0}, "no such demo file");
  const std::string text = readWholeFile(path);
  return parseDemo(std::vector<uint8_t>(text.begin(), text.end()), path.string());
}

void requirePlayableIn(const Demo& demo, const world::Wad& wad) {
  const FileLoc where{demo.source, 0};
  const auto contents = wad.contents();
  if (contents.size() < 4 || contents[0] != 'I') {
    throw InputError(where, fmt::format("{} is a PWAD; the engine plays demos of an IWAD (such as "
                                        "freedoom2.wad)",
                                        wad.label()));
  }
  const std::string map = demo.mapName(wad);
  if (!wad.find(map))
    throw InputError(where, fmt::format("the demo plays {}, which {} does not have: a demo for "
                                        "another WAD",
                                        map, wad.label()));
}

}  // namespace gamecomic::importer
