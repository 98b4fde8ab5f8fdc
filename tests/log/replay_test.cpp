// State at any tick from keyframes equals a replay from tick 0.
#include "log/replay.h"

#include <catch2/catch.hpp>

#include "core/random.h"
#include "log/reader.h"
#include "support/synthetic_log.h"
#include "support/test_paths.h"

using namespace gamecomic;

namespace {

std::vector<EntityState> replayFromStart(const Session& session, int t) {
  std::vector<EntityState> state = initialState(session);
  for (const Tick& tick : session.ticks) {
    if (tick.t > t) break;
    applyTick(session, tick, state);
  }
  return state;
}

}  // namespace

TEST_CASE("state at a random tick equals a replay from tick 0") {
  const Session session =
      testing::makeSyntheticSession({.ticks = 1500, .entities = 30, .zones = 6, .seed = 5});
  const Replay replay(session, 16);
  Rng rng(11);
  for (int i = 0; i < 60; ++i) {
    const int t = static_cast<int>(rng.uniformInt(0, session.lastTick() + 10));
    REQUIRE(replay.stateAt(t) == replayFromStart(session, t));
  }
}

TEST_CASE("the sample log replays to what happened in it") {
  const Session session = readSession(testing::sourceDir() / "samples/logs/courtyard.xml");
  const Replay replay(session, 4);
  const int green = session.findEntity("green");
  const int zombie = session.findEntity("m1");
  const int shotgun = session.findEntity("i1");
  CHECK(replay.stateAt(0)[green].x == -192);
  CHECK(replay.stateAt(200)[green].shielded);
  CHECK_FALSE(replay.stateAt(400)[green].shielded);
  CHECK(replay.stateAt(283)[zombie].health == 8);
  CHECK(replay.stateAt(284)[zombie].health == -27);
  CHECK(replay.stateAt(209)[shotgun].present);
  CHECK_FALSE(replay.stateAt(210)[shotgun].present);
  CHECK(session.zones[replay.stateAt(250)[green].zone].name == "the courtyard");
}

TEST_CASE("an entity that spawns later is absent before its tick") {
  Session session =
      testing::makeSyntheticSession({.ticks = 100, .entities = 6, .zones = 2, .seed = 1});
  Entity late;
  late.id = "late";
  late.entityClass = "monster";
  late.spawnTick = session.ticks.at(20).t;
  late.initial.x = 5;
  session.entities.push_back(late);
  session.ticks.at(20).spawned.push_back(static_cast<int>(session.entities.size()) - 1);
  const Replay replay(session, 8);
  CHECK_FALSE(replay.stateAt(late.spawnTick - 1).back().present);
  CHECK(replay.stateAt(late.spawnTick).back().present);
  CHECK(replay.stateAt(late.spawnTick).back().x == 5);
}
