// Doors and lifts: their states and how many tics each takes.
#include "sim/mover.h"

#include <catch2/catch.hpp>

#include "sim/small_world.h"

namespace gamecomic::sim {
namespace {

bool nobody() { return false; }
bool somebody() { return true; }

Mover door() {
  Mover mover;
  mover.sector = 3;
  mover.door = true;
  mover.rest = 0;   // closed
  mover.away = 16;  // open: four tics away at 4 units a tic
  mover.current = 0;
  return mover;
}

TEST_CASE("a door opens in four tics, stays open for its wait, closes and comes to rest") {
  Mover mover = door();
  REQUIRE(mover.start(10, 2));
  CHECK(mover.by == 2);
  CHECK(mover.state == MoverState::kMovingAway);
  for (int t = 11; t <= 13; ++t) {
    CHECK(mover.advance(t, nobody) == MoverStep::kMoved);
    CHECK(mover.state == MoverState::kMovingAway);
  }
  CHECK(mover.current == 12);
  mover.advance(14, nobody);
  CHECK(mover.state == MoverState::kAway);
  CHECK(mover.current == 16);
  CHECK(mover.awayUntil == 14 + kDoorOpenTics);
  for (int t = 15; t < 14 + kDoorOpenTics; ++t) mover.advance(t, nobody);
  CHECK(mover.state == MoverState::kAway);
  const int closing = 14 + kDoorOpenTics;
  CHECK(mover.advance(closing, nobody) == MoverStep::kMoved);
  CHECK(mover.state == MoverState::kReturning);
  CHECK(mover.current == 16);
  for (int t = closing + 1; t <= closing + 3; ++t) {
    CHECK(mover.advance(t, nobody) == MoverStep::kMoved);
    CHECK(mover.state == MoverState::kReturning);
  }
  CHECK(mover.advance(closing + 4, nobody) == MoverStep::kCameToRest);
  CHECK(mover.state == MoverState::kAtRest);
  CHECK(mover.current == 0);
}

TEST_CASE("a body in the doorway keeps a door open past its wait") {
  Mover mover = door();
  mover.start(0, 0);
  for (int t = 1; t <= 4; ++t) mover.advance(t, nobody);
  REQUIRE(mover.state == MoverState::kAway);
  mover.advance(mover.awayUntil + 10, somebody);
  CHECK(mover.state == MoverState::kAway);
}

TEST_CASE("a closing door that meets a body opens again without moving that tic") {
  Mover mover = door();
  mover.start(0, 0);
  for (int t = 1; t <= 4; ++t) mover.advance(t, nobody);
  const int closing = mover.awayUntil;
  mover.advance(closing, nobody);
  mover.advance(closing + 1, nobody);
  REQUIRE(mover.current == 12);
  CHECK(mover.advance(closing + 2, somebody) == MoverStep::kReopened);
  CHECK(mover.state == MoverState::kMovingAway);
  CHECK(mover.current == 12);
  mover.advance(closing + 3, nobody);
  CHECK(mover.state == MoverState::kAway);
  CHECK(mover.awayUntil == closing + 3 + kDoorOpenTics);
}

TEST_CASE("a door asked to open while open stays open longer and sets off no second time") {
  Mover mover = door();
  mover.start(0, 0);
  for (int t = 1; t <= 4; ++t) mover.advance(t, nobody);
  REQUIRE(mover.awayUntil == 4 + kDoorOpenTics);
  CHECK_FALSE(mover.start(100, 1));
  CHECK(mover.awayUntil == 100 + kDoorOpenTics);
  CHECK(mover.by == 0);
  CHECK_FALSE(mover.start(20, 1));  // an earlier wish does not shorten the wait
  CHECK(mover.awayUntil == 100 + kDoorOpenTics);
}

TEST_CASE("a lift lowers, waits its own time whoever stands on it, and rises again") {
  Mover lift;
  lift.door = false;
  lift.rest = 64;  // raised
  lift.away = 0;   // lowered: sixteen tics down
  lift.current = 64;
  const auto unasked = [] {
    FAIL("a lift does not ask who stands on it");
    return true;
  };
  REQUIRE(lift.start(0, 0));
  for (int t = 1; t <= 15; ++t) lift.advance(t, unasked);
  CHECK(lift.state == MoverState::kMovingAway);
  CHECK(lift.current == 4);
  lift.advance(16, unasked);
  CHECK(lift.state == MoverState::kAway);
  CHECK(lift.awayUntil == 16 + kLiftWaitTics);
  lift.advance(16 + kLiftWaitTics, unasked);
  CHECK(lift.state == MoverState::kReturning);
  int t = 16 + kLiftWaitTics;
  while (lift.advance(++t, unasked) != MoverStep::kCameToRest) REQUIRE(t < 1000);
  CHECK(t == 16 + kLiftWaitTics + 16);
  CHECK(lift.current == 64);
}

TEST_CASE("a map's sectors that neither open nor lower have no mover") {
  const world::World& world = testing::smallWorld();
  Movers movers(world, world.spatial);
  CHECK(movers.all().empty());
  CHECK(movers.ofSector(0) == nullptr);
  CHECK(movers.ofSector(-1) == nullptr);
  CHECK(movers.ofSector(99) == nullptr);
}

}  // namespace
}  // namespace gamecomic::sim
