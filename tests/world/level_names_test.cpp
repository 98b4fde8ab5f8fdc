// Level names from a WAD's DEHACKED lump: Freedoom's own, and lumps written here.
#include "world/level_names.h"

#include <catch2/catch.hpp>

#include "world/wad_builder.h"

namespace gamecomic::world {
namespace {

using testing::LumpBytes;
using testing::makeWad;
using testing::SyntheticMap;

std::vector<uint8_t> bytesOf(std::string_view text) { return {text.begin(), text.end()}; }

// A WAD of the synthetic map with a DEHACKED lump of that text.
Wad wadWithDehacked(std::string_view text) {
  std::vector<LumpBytes> lumps = SyntheticMap().lumps();
  lumps.push_back({"DEHACKED", bytesOf(text)});
  return Wad::fromBytes("test.wad", makeWad(lumps));
}

}  // namespace

TEST_CASE("freedoom2.wad names its maps, without the MAP01 before the name") {
  const Wad wad = Wad::open(kFreedoom2Path);
  CHECK(levelName(wad, "MAP01") == "Hydroelectric Plant");
  CHECK(levelName(wad, "MAP11") == "Infinite Plain");
  CHECK(levelName(wad, "map20") == "Blood Ember Fortress");
  CHECK(levelName(wad, "MAP32") == "Not Sure");
}

TEST_CASE("freedoom1.wad names its maps, without the C1M1 before the name") {
  const Wad wad = Wad::open(kFreedoom1Path);
  CHECK(levelName(wad, "E1M1") == "Outer Prison");
  CHECK(levelName(wad, "E2M5") == "Fortress 31");
  CHECK(levelName(wad, "E3M9") == "Acquainted With Grief");
  CHECK(levelName(wad, "E4M9") == "Operations");
}

TEST_CASE("a WAD with no DEHACKED lump names no level") {
  const Wad wad = Wad::fromBytes("test.wad", makeWad(SyntheticMap().lumps()));
  CHECK_FALSE(levelName(wad, "MAP01"));
}

TEST_CASE("a map with no string of its own, or a name Doom gives no string, has no name") {
  const Wad wad = wadWithDehacked("[STRINGS]\nHUSTR_2 = MAP02: Elsewhere\n");
  CHECK_FALSE(levelName(wad, "MAP01"));
  CHECK(levelName(wad, "MAP02") == "Elsewhere");
  CHECK_FALSE(levelName(wad, "MAP33"));
  CHECK_FALSE(levelName(wad, "MAP00"));
  CHECK_FALSE(levelName(wad, "START"));
  CHECK_FALSE(levelName(wad, ""));
}

TEST_CASE("a name is read as BEX writes it: any case, continued lines, the last one counting") {
  const Wad wad = wadWithDehacked(
      "Patch File for DeHackEd v3.0\r\n[strings]\r\n# HUSTR_1 = a comment\r\n"
      "hustr_1 = MAP01: First\r\nHUSTR_1=MAP01: The Long \\\r\n   Way \\\r\n  Home\r\n"
      "HUSTR_E1M1 = E1M1: Hangar\r\n");
  CHECK(levelName(wad, "MAP01") == "The Long Way Home");
  CHECK(levelName(wad, "E1M1") == "Hangar");
}

TEST_CASE("only the [STRINGS] section names levels") {
  const Wad wad = wadWithDehacked(
      "HUSTR_1 = before any section\n[PARS]\nHUSTR_2 = in the pars\n[STRINGS]\n"
      "HUSTR_3 = MAP03: Third\nThing 1 (Player)\nHUSTR_4 = in a thing\n");
  CHECK_FALSE(levelName(wad, "MAP01"));
  CHECK_FALSE(levelName(wad, "MAP02"));
  CHECK(levelName(wad, "MAP03") == "Third");
  CHECK_FALSE(levelName(wad, "MAP04"));
}

TEST_CASE("a name keeps its words and its colons but not the level's id") {
  const Wad wad = wadWithDehacked(
      "[STRINGS]\nHUSTR_1 = level 1: entryway\nHUSTR_2 = The Return: Part Two\n"
      "HUSTR_3 = MAP03\nHUSTR_4 = MAP04:\nHUSTR_5 =\nHUSTR_6 = Sixth\n");
  CHECK(levelName(wad, "MAP01") == "entryway");
  CHECK(levelName(wad, "MAP02") == "The Return: Part Two");
  CHECK_FALSE(levelName(wad, "MAP03"));
  CHECK_FALSE(levelName(wad, "MAP04"));
  CHECK_FALSE(levelName(wad, "MAP05"));
  CHECK(levelName(wad, "MAP06") == "Sixth");
}

TEST_CASE("control characters and bytes that are not UTF-8 are left out of a name") {
  const Wad wad = wadWithDehacked(
      "[STRINGS]\nHUSTR_1 = MAP01: Dark\x1b[2J\tCave\\nof\x7f Bones\n"
      "HUSTR_2 = H\xc3\xb6hle \xc2\x85 Tief\xef\xbf\xbe\n"
      "HUSTR_3 = Bad\xff\xfe Bytes \xc3\xb6\n");
  CHECK(levelName(wad, "MAP01") == "Dark [2J Cave of Bones");
  CHECK(levelName(wad, "MAP02") == "H\xc3\xb6hle Tief");
  CHECK(levelName(wad, "MAP03") == "Bad Bytes");
}

TEST_CASE("a string too long to be a name is none") {
  const Wad wad = wadWithDehacked("[STRINGS]\nHUSTR_1 = " + std::string(101, 'x') + "\n");
  CHECK_FALSE(levelName(wad, "MAP01"));
}

}  // namespace gamecomic::world
