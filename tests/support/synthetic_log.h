// Generated session logs of any size for tests and benchmarks: players and monsters wandering
// between zones, seeing, shooting and hitting each other, talking, picking things up.
#pragma once

#include <cstdint>

#include "log/session.h"

namespace gamecomic::testing {

struct SyntheticOptions {
  int ticks = 5574;    // the paper's session
  int entities = 100;  // players (2), monsters and items
  int zones = 12;
  uint64_t seed = 1;
};

Session makeSyntheticSession(const SyntheticOptions& options);

}  // namespace gamecomic::testing
