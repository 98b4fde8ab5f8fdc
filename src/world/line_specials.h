// Doom's line specials by name: what a line does when it is walked over, used or shot. The one
// table that the world (doors, lifts, zones, the navigation graph), the simulator and the
// command line read; a special not in it does nothing GameComic models.
#pragma once

#include <string_view>
#include <vector>

#include "world/things.h"

namespace gamecomic::world {

enum class LineAction : uint8_t {
  kDoorBehind,       // opens the sector on the line's back side (a door used by hand)
  kDoorTagged,       // opens or closes the sectors with the line's tag
  kLift,             // lowers the tagged floors for a while, then raises them again
  kLowerFloor,       // lowers the tagged floors (a walker steps down onto them)
  kRaiseFloor,       // raises the tagged floors, platforms that go up, perpetual lifts
  kTeleport,         // takes a walker to the teleport landing in the tagged sector
  kMonsterTeleport,  // the same, for monsters only
  kExit,             // ends the level
};

struct LineSpecial {
  int number = 0;         // as in LINEDEFS
  std::string_view name;  // Doom's own description: "DR door open wait close"
  LineAction action = LineAction::kDoorBehind;
  KeyColor key = KeyColor::kNone;  // the key a door asks for
};

// The special of that number, nullptr for one the table does not know.
const LineSpecial* lineSpecial(int number);
// The whole table, sorted by number.
const std::vector<LineSpecial>& lineSpecials();

// Whether the line of that special has this action.
bool lineActs(int special, LineAction action);

}  // namespace gamecomic::world
