// A vanilla demo of MAP01 written by a script, for the importer's tests.
#pragma once

#include <string>

namespace gamecomic::testing {

// A vanilla demo of MAP01, played by a script. The players start in a column
// facing east, indigo 48 units south of green: indigo turns north and fires at green over and
// over, green gets up again each time (use), brown walks to and fro, red stands.
inline std::string scriptedDemo(int players, bool deathmatch, int tics) {
  std::string bytes = {109, 2, 1, 1, static_cast<char>(deathmatch ? 1 : 0), 0, 0, 0, 0};
  for (int i = 0; i < 4; ++i) bytes.push_back(i < players ? 1 : 0);
  constexpr char kFire = 1, kUse = 2, kQuarterTurn = 0x40;
  for (int t = 0; t < tics; ++t) {
    for (int p = 0; p < players; ++p) {
      char forward = 0, turn = 0, buttons = 0;
      if (p == 0 && t % 35 == 34) buttons = kUse;
      if (p == 1) {
        turn = t == 0 ? kQuarterTurn : 0;
        buttons = t % 4 < 2 ? kFire : 0;
      }
      if (p == 2) forward = (t / 35) % 2 == 0 ? 25 : -25;
      bytes += {forward, 0, turn, buttons};
    }
  }
  bytes.push_back(static_cast<char>(0x80));
  return bytes;
}

}  // namespace gamecomic::testing
