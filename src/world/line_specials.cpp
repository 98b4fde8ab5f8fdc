// The table of line specials (see line_specials.h), from Doom's linedef types.
#include "world/line_specials.h"

#include <algorithm>
#include <cassert>

namespace gamecomic::world {
namespace {

using enum LineAction;

const std::vector<LineSpecial> kSpecials = {
    {1, "DR door open wait close", kDoorBehind},
    {2, "W1 door open stay", kDoorTagged},
    {3, "W1 door close", kDoorTagged},
    {4, "W1 door open wait close", kDoorTagged},
    {5, "W1 floor raise to lowest ceiling", kRaiseFloor},
    {10, "W1 lift", kLift},
    {11, "S1 exit", kExit},
    {16, "W1 door close wait open", kDoorTagged},
    {18, "S1 floor raise to next higher", kRaiseFloor},
    {19, "W1 floor lower to highest", kLowerFloor},
    {20, "S1 platform raise to next higher, change texture", kRaiseFloor},
    {21, "S1 lift", kLift},
    {22, "W1 platform raise to next higher, change texture", kRaiseFloor},
    {23, "S1 floor lower to lowest", kLowerFloor},
    {24, "G1 floor raise to lowest ceiling", kRaiseFloor},
    {26, "DR door open wait close, blue key", kDoorBehind, KeyColor::kBlue},
    {27, "DR door open wait close, yellow key", kDoorBehind, KeyColor::kYellow},
    {28, "DR door open wait close, red key", kDoorBehind, KeyColor::kRed},
    {29, "S1 door open wait close", kDoorTagged},
    {31, "D1 door open stay", kDoorBehind},
    {32, "D1 door open stay, blue key", kDoorBehind, KeyColor::kBlue},
    {33, "D1 door open stay, red key", kDoorBehind, KeyColor::kRed},
    {34, "D1 door open stay, yellow key", kDoorBehind, KeyColor::kYellow},
    {36, "W1 floor lower to 8 above highest, fast", kLowerFloor},
    {37, "W1 floor lower to lowest, change texture", kLowerFloor},
    {38, "W1 floor lower to lowest", kLowerFloor},
    {39, "W1 teleport", kTeleport},
    {42, "SR door close", kDoorTagged},
    {45, "SR floor lower to highest", kLowerFloor},
    {46, "GR door open stay", kDoorTagged},
    {47, "G1 platform raise to next higher, change texture", kRaiseFloor},
    {50, "S1 door close", kDoorTagged},
    {51, "S1 secret exit", kExit},
    {52, "W1 exit", kExit},
    {53, "W1 perpetual platform start", kRaiseFloor},
    {55, "S1 floor raise to 8 below lowest ceiling, crush", kRaiseFloor},
    {56, "W1 floor raise to 8 below lowest ceiling, crush", kRaiseFloor},
    {58, "W1 floor raise by 24", kRaiseFloor},
    {59, "W1 floor raise by 24, change texture", kRaiseFloor},
    {60, "SR floor lower to lowest", kLowerFloor},
    {61, "SR door open stay", kDoorTagged},
    {62, "SR lift", kLift},
    {63, "SR door open wait close", kDoorTagged},
    {64, "SR floor raise to lowest ceiling", kRaiseFloor},
    {65, "SR floor raise to 8 below lowest ceiling, crush", kRaiseFloor},
    {68, "SR platform raise to next higher, change texture", kRaiseFloor},
    {69, "SR floor raise to next higher", kRaiseFloor},
    {70, "SR floor lower to 8 above highest, fast", kLowerFloor},
    {71, "S1 floor lower to 8 above highest, fast", kLowerFloor},
    {75, "WR door close", kDoorTagged},
    {76, "WR door close wait open", kDoorTagged},
    {82, "WR floor lower to lowest", kLowerFloor},
    {83, "WR floor lower to highest", kLowerFloor},
    {84, "WR floor lower to lowest, change texture", kLowerFloor},
    {86, "WR door open stay", kDoorTagged},
    {87, "WR perpetual platform start", kRaiseFloor},
    {88, "WR lift", kLift},
    {90, "WR door open wait close", kDoorTagged},
    {91, "WR floor raise to lowest ceiling", kRaiseFloor},
    {92, "WR floor raise by 24", kRaiseFloor},
    {93, "WR floor raise by 24, change texture", kRaiseFloor},
    {94, "WR floor raise to 8 below lowest ceiling, crush", kRaiseFloor},
    {95, "WR platform raise to next higher, change texture", kRaiseFloor},
    {96, "WR floor raise by shortest lower texture", kRaiseFloor},
    {97, "WR teleport", kTeleport},
    {98, "WR floor lower to 8 above highest, fast", kLowerFloor},
    {99, "SR door open stay fast, blue key", kDoorTagged, KeyColor::kBlue},
    {101, "S1 floor raise to lowest ceiling", kRaiseFloor},
    {102, "S1 floor lower to highest", kLowerFloor},
    {103, "S1 door open stay", kDoorTagged},
    {105, "WR door open wait close, fast", kDoorTagged},
    {106, "WR door open stay, fast", kDoorTagged},
    {107, "WR door close, fast", kDoorTagged},
    {108, "W1 door open wait close, fast", kDoorTagged},
    {109, "W1 door open stay, fast", kDoorTagged},
    {110, "W1 door close, fast", kDoorTagged},
    {111, "S1 door open wait close, fast", kDoorTagged},
    {112, "S1 door open stay, fast", kDoorTagged},
    {113, "S1 door close, fast", kDoorTagged},
    {114, "SR door open wait close, fast", kDoorTagged},
    {115, "SR door open stay, fast", kDoorTagged},
    {116, "SR door close, fast", kDoorTagged},
    {117, "DR door open wait close, fast", kDoorBehind},
    {118, "D1 door open stay, fast", kDoorBehind},
    {119, "W1 floor raise to next higher", kRaiseFloor},
    {120, "WR lift, fast", kLift},
    {121, "W1 lift, fast", kLift},
    {122, "S1 lift, fast", kLift},
    {123, "SR lift, fast", kLift},
    {124, "W1 secret exit", kExit},
    {125, "W1 teleport, monsters only", kMonsterTeleport},
    {126, "WR teleport, monsters only", kMonsterTeleport},
    {128, "WR floor raise to next higher", kRaiseFloor},
    {129, "WR floor raise to next higher, fast", kRaiseFloor},
    {130, "W1 floor raise to next higher, fast", kRaiseFloor},
    {131, "S1 floor raise to next higher, fast", kRaiseFloor},
    {132, "SR floor raise to next higher, fast", kRaiseFloor},
    {133, "S1 door open stay fast, blue key", kDoorTagged, KeyColor::kBlue},
    {134, "SR door open stay fast, red key", kDoorTagged, KeyColor::kRed},
    {135, "S1 door open stay fast, red key", kDoorTagged, KeyColor::kRed},
    {136, "SR door open stay fast, yellow key", kDoorTagged, KeyColor::kYellow},
    {137, "S1 door open stay fast, yellow key", kDoorTagged, KeyColor::kYellow},
    {140, "S1 floor raise by 512", kRaiseFloor},
};

}  // namespace

const std::vector<LineSpecial>& lineSpecials() {
  assert(std::is_sorted(kSpecials.begin(), kSpecials.end(),
                        [](const auto& a, const auto& b) { return a.number < b.number; }));
  return kSpecials;
}

const LineSpecial* lineSpecial(int number) {
  const auto found =
      std::lower_bound(kSpecials.begin(), kSpecials.end(), number,
                       [](const LineSpecial& special, int n) { return special.number < n; });
  return found != kSpecials.end() && found->number == number ? &*found : nullptr;
}

bool lineActs(int special, LineAction action) {
  const LineSpecial* found = lineSpecial(special);
  return found && found->action == action;
}

}  // namespace gamecomic::world
