// The one table of Doom's line specials, and what the world makes of a line that has one.
#include "world/line_specials.h"

#include <catch2/catch.hpp>
#include <set>

#include "world/map.h"
#include "world/spatial.h"
#include "world/wad.h"
#include "world/wad_builder.h"

namespace gamecomic::world {
namespace {

TEST_CASE("the table of line specials is sorted, each number once, each with a name") {
  const std::vector<LineSpecial>& table = lineSpecials();
  std::set<int> numbers;
  for (size_t i = 0; i < table.size(); ++i) {
    CHECK_FALSE(table[i].name.empty());
    CHECK(numbers.insert(table[i].number).second);
    if (i > 0) CHECK(table[i - 1].number < table[i].number);
  }
  CHECK(lineSpecial(0) == nullptr);
  CHECK(lineSpecial(9999) == nullptr);
}

TEST_CASE("walkers teleport on 39 and 97, and 125 and 126 are for monsters only") {
  CHECK(lineActs(39, LineAction::kTeleport));
  CHECK(lineActs(97, LineAction::kTeleport));
  CHECK(lineActs(125, LineAction::kMonsterTeleport));
  CHECK(lineActs(126, LineAction::kMonsterTeleport));
  CHECK_FALSE(lineActs(125, LineAction::kTeleport));
}

TEST_CASE("key doors name their key and exits are exits") {
  CHECK(lineSpecial(26)->key == KeyColor::kBlue);
  CHECK(lineSpecial(27)->key == KeyColor::kYellow);
  CHECK(lineSpecial(28)->key == KeyColor::kRed);
  CHECK(lineSpecial(1)->key == KeyColor::kNone);
  CHECK(lineSpecial(1)->action == LineAction::kDoorBehind);
  CHECK(lineSpecial(135)->action == LineAction::kDoorTagged);
  for (int exit : {11, 51, 52, 124}) CHECK(lineActs(exit, LineAction::kExit));
}

TEST_CASE("a door line makes the sector behind it a door, a lift line its tagged sector a lift") {
  testing::SyntheticMap source;
  source.lines[4].special = 26;  // the box's south side: a blue door into the box
  source.lines[5].special = 62;  // its east side: a lift of tag 7
  source.lines[5].tag = 7;
  source.sectors[1].tag = 7;
  const Map map = readMap(Wad::fromBytes("doors.wad", testing::makeWad(source.lumps())), "MAP01");
  const std::vector<SectorMotion> motions = sectorMotions(map);
  CHECK(motions[1].door);
  CHECK(motions[1].key == KeyColor::kBlue);
  CHECK(motions[1].lift);
  CHECK_FALSE(motions[0].door);
  CHECK_FALSE(motions[0].lift);
}

}  // namespace
}  // namespace gamecomic::world
