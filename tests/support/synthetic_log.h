// Generated session logs of any size for tests and benchmarks: players and monsters wandering
// between zones, seeing, shooting and hitting each other, talking, picking things up.
#pragma once

#include <cstdint>
#include <string>

#include "log/session.h"

namespace gamecomic::testing {

struct SyntheticOptions {
  int ticks = 5574;    // the paper's session
  int entities = 100;  // players (2), monsters and items
  int zones = 12;
  uint64_t seed = 1;
};

Session makeSyntheticSession(const SyntheticOptions& options);

// An entity present from the start at (x, y) on the floor, facing angle, with 100 health,
// named after its id ("green": "Green"); a monster is an imp.
Entity entityAt(const std::string& id, const std::string& entityClass, double x, double y,
                double angle = 0);

}  // namespace gamecomic::testing
