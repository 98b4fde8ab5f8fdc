// Reading and checking demos before an engine plays them.
#include "importer/demo.h"

#include <catch2/catch.hpp>
#include <vector>

#include "core/error.h"
#include "world/wad.h"

using gamecomic::InputError;
using gamecomic::importer::Demo;
using gamecomic::importer::parseDemo;

namespace {

// A vanilla 1.9 demo of MAP01 for the players given, `tics` tics of standing still, then the
// end marker.
std::vector<uint8_t> vanillaDemo(int tics, int players = 1, int map = 1) {
  std::vector<uint8_t> bytes = {109, 2, 1, static_cast<uint8_t>(map), 0, 0, 0, 0, 0};
  for (int i = 0; i < 4; ++i) bytes.push_back(i < players ? 1 : 0);
  for (int t = 0; t < tics * players; ++t) bytes.insert(bytes.end(), {0, 0, 0, 0});
  bytes.push_back(0x80);
  return bytes;
}

std::string messageOf(std::vector<uint8_t> bytes) {
  try {
    parseDemo(std::move(bytes), "run.lmp");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a vanilla demo's header and length are read") {
  const Demo demo = parseDemo(vanillaDemo(70, 2, 7), "run.lmp");
  CHECK(demo.version == 109);
  CHECK(demo.skill == 2);
  CHECK(demo.map == 7);
  CHECK(demo.players() == 2);
  CHECK(demo.multiplayer());
  CHECK(demo.tics == 70);
}

TEST_CASE("a Boom or MBF demo is refused, naming its format") {
  std::vector<uint8_t> boom = vanillaDemo(10);
  boom[0] = 203;
  CHECK(messageOf(boom) ==
        "run.lmp: a demo of MBF (version 203), which the engine cannot play: it plays vanilla "
        "Doom 1.9 demos (version 109, or 111 for longtics)");
  boom[0] = 255;
  CHECK(messageOf(boom).find("a newer port's extended format") != std::string::npos);
}

TEST_CASE("a demo of the old format (Doom 1.0 to 1.2) is refused") {
  std::vector<uint8_t> old = {2, 1, 1, 1, 0, 0, 0, 0x80};
  CHECK(messageOf(old).find("Doom 1.0 to 1.2") != std::string::npos);
}

TEST_CASE("a demo cut short is truncated, with or without a whole last tic") {
  std::vector<uint8_t> bytes = vanillaDemo(10);
  bytes.pop_back();  // the end marker
  CHECK(messageOf(bytes) ==
        "run.lmp: truncated: the demo stops after 10 tics without its end marker");
  bytes.pop_back();
  CHECK(messageOf(bytes) ==
        "run.lmp: truncated: tic 10 is cut short and the end marker is missing");
  CHECK(messageOf({109, 2, 1}) == "run.lmp: too short for a Doom demo's header");
  CHECK(messageOf({}) == "run.lmp: an empty file, not a Doom demo");
}

TEST_CASE("a demo with no player in the game is refused") {
  std::vector<uint8_t> bytes = vanillaDemo(3);
  bytes[9] = 0;
  CHECK(messageOf(bytes) == "run.lmp: no player is in the game");
}

TEST_CASE("a demo for a map the WAD lacks is a demo for another WAD") {
  const auto wad = gamecomic::world::Wad::open(gamecomic::world::kFreedoom2Path);
  CHECK_NOTHROW(requirePlayableIn(parseDemo(vanillaDemo(1, 1, 15), "run.lmp"), wad));
  const Demo other = parseDemo(vanillaDemo(1, 1, 33), "run.lmp");
  CHECK_THROWS_WITH(requirePlayableIn(other, wad),
                    "run.lmp: the demo plays MAP33, which freedoom2.wad does not have: a demo for "
                    "another WAD");
}

TEST_CASE("a missing demo file is named") {
  CHECK_THROWS_WITH(gamecomic::importer::readDemo("/nonexistent/run.lmp"),
                    "/nonexistent/run.lmp: no such demo file");
}
