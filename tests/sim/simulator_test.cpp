// Simulated sessions on real Freedoom maps: deterministic, eventful, and physically sound.
#include "sim/simulator.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "log/reader.h"
#include "log/replay.h"
#include "log/writer.h"
#include "world/map.h"
#include "world/wad.h"
#include "world/world.h"

using namespace gamecomic;

namespace {

sim::Scenario scenarioFor(const std::string& map, sim::Mode mode, double seconds, uint64_t seed) {
  sim::Scenario scenario;
  scenario.map = map;
  scenario.mode = mode;
  scenario.seconds = seconds;
  scenario.seed = seed;
  scenario.players = sim::defaultPlayers(
      mode == sim::Mode::kCoop ? std::vector<std::string>{"green", "blue"}
                               : std::vector<std::string>{"green", "blue", "brown", "red"});
  return scenario;
}

// The first line where two texts differ, or "" when they are the same.
std::string firstDifference(const std::string& a, const std::string& b) {
  std::istringstream left(a), right(b);
  std::string l, r;
  for (int line = 1;; ++line) {
    const bool moreLeft = static_cast<bool>(std::getline(left, l));
    const bool moreRight = static_cast<bool>(std::getline(right, r));
    if (!moreLeft && !moreRight) return "";
    if (l != r || moreLeft != moreRight)
      return "line " + std::to_string(line) + ": " + l + " | " + r;
  }
}

std::string written(const Session& session) {
  std::ostringstream out;
  writeSession(session, out);
  return out.str();
}

const world::World& worldOf(const std::string& wad, const std::string& map) {
  static std::map<std::string, world::World> worlds;
  const std::string key = wad + "/" + map;
  auto found = worlds.find(key);
  if (found == worlds.end()) found = worlds.emplace(key, world::loadWorld(wad, map)).first;
  return found->second;
}

struct Tally {
  std::map<std::string, int> events;
  std::map<std::string, std::set<int>> zonesOf;  // player id -> zones entered
  std::map<std::string, int> firedBy;
  int playerLines = 0;
};

Tally tally(const Session& session) {
  Tally t;
  for (const Tick& tick : session.ticks) {
    for (const Event& event : tick.events) {
      ++t.events[event.kind];
      const Entity& a = session.entities[event.a];
      if (a.entityClass != "player") continue;
      if (event.kind == "enter") t.zonesOf[a.id].insert(event.zone);
      if (event.kind == "shoot") ++t.firedBy[a.id];
      if (event.kind == "say") ++t.playerLines;
    }
  }
  return t;
}

// Every logged position of a player or monster lies inside a sector, on its floor (doors and
// lifts move, so their sectors are allowed the span they move in).
void checkPositions(const Session& session, const world::World& world) {
  const Replay replay(session, 32);
  for (int t = 0; t <= session.lastTick(); t += 35) {
    const auto state = replay.stateAt(t);
    for (size_t e = 0; e < state.size(); ++e) {
      const Entity& entity = session.entities[e];
      if (!state[e].present || (entity.entityClass != "player" && entity.entityClass != "monster"))
        continue;
      const int sector = world.spatial.sectorAt({state[e].x, state[e].y});
      INFO(entity.id << " at tick " << t << " (" << state[e].x << ", " << state[e].y << ", "
                     << state[e].z << ")");
      REQUIRE(sector != world::kNoIndex);
      const auto& motion = world.motions[static_cast<size_t>(sector)];
      if (motion.lift || motion.door) continue;
      // The body may stand over a ledge: its feet are on the highest floor under it.
      const double floor = world.spatial.spanUnder({state[e].x, state[e].y}, 64).floor;
      const double own = world.spatial.heights(sector).floor;
      REQUIRE(state[e].z >= std::min(floor, own) - 1);
      REQUIRE(state[e].z <= std::max(floor, own) + 1);
    }
  }
}

}  // namespace

TEST_CASE("the same scenario and seed give the same log, byte for byte") {
  const world::World& world = worldOf(world::kFreedoom2Path, "MAP01");
  const auto scenario = scenarioFor("MAP01", sim::Mode::kCoop, 20, 5);
  const std::string first = written(sim::simulate(scenario, world, "freedoom2.wad").session);
  const std::string second = written(sim::simulate(scenario, world, "freedoom2.wad").session);
  CHECK(first == second);
  auto other = scenario;
  other.seed = 6;
  CHECK(written(sim::simulate(other, world, "freedoom2.wad").session) != first);
}

TEST_CASE("two bots on MAP01 for 60 seconds move, fight, kill and talk") {
  const world::World& world = worldOf(world::kFreedoom2Path, "MAP01");
  const auto result =
      sim::simulate(scenarioFor("MAP01", sim::Mode::kCoop, 60, 1), world, "freedoom2.wad");
  Tally t = tally(result.session);
  CHECK(t.zonesOf["green"].size() >= 3);
  CHECK(t.zonesOf["blue"].size() >= 3);
  CHECK(t.firedBy["green"] > 0);
  CHECK(t.firedBy["blue"] > 0);
  CHECK(t.events.at("hit") > 0);
  CHECK(t.events.at("die") > 0);
  CHECK(t.playerLines >= 2);
  // The log it writes is a valid log that reads back the same.
  const std::string text = written(result.session);
  CHECK(firstDifference(written(parseSession(text, "simulated.xml")), text) == "");
  checkPositions(result.session, world);
}

TEST_CASE("sessions on other maps of both WADs are eventful and sound") {
  struct Case {
    const char* wad;
    const char* map;
    sim::Mode mode;
  };
  const Case cases[] = {{world::kFreedoom1Path, "E1M1", sim::Mode::kCoop},
                        {world::kFreedoom1Path, "E2M3", sim::Mode::kCoop},
                        {world::kFreedoom2Path, "MAP07", sim::Mode::kDeathmatch},
                        {world::kFreedoom2Path, "MAP03", sim::Mode::kCoop}};
  for (const Case& c : cases) {
    INFO(c.map);
    const world::World& world = worldOf(c.wad, c.map);
    const auto result = sim::simulate(scenarioFor(c.map, c.mode, 60, 3), world, "w.wad");
    Tally t = tally(result.session);
    size_t zones = 0;
    for (const auto& [id, entered] : t.zonesOf) zones = std::max(zones, entered.size());
    CHECK(zones >= 2);
    CHECK(t.events["shoot"] > 0);
    CHECK(t.events["see"] > 0);
    checkPositions(result.session, world);
  }
}

TEST_CASE("on MAP07 the bots raise their start pit's floor with its switch and get out to fight") {
  const world::World& world = worldOf(world::kFreedoom2Path, "MAP07");
  // The players start in a pit whose floor a switch raises; nothing around it is lower.
  const auto start = std::find_if(world.map.things.begin(), world.map.things.end(),
                                  [](const world::Thing& thing) { return thing.type == 1; });
  REQUIRE(start != world.map.things.end());
  const int pit = world.spatial.sectorAt({start->x, start->y});
  REQUIRE(pit != world::kNoIndex);
  const world::SectorMotion& motion = world.motions[static_cast<size_t>(pit)];
  const double floor = world.spatial.heights(pit).floor;
  CHECK(motion.lift);
  CHECK(motion.liftFloor(floor) > floor);
  for (uint64_t seed : {1, 2}) {
    INFO("seed " << seed);
    const auto result =
        sim::simulate(scenarioFor("MAP07", sim::Mode::kCoop, 60, seed), world, "freedoom2.wad");
    Tally t = tally(result.session);
    CHECK(t.zonesOf["green"].size() >= 3);
    CHECK(t.zonesOf["blue"].size() >= 3);
    CHECK(t.events["lift"] > 0);
    CHECK(t.events["kill"] > 0);
    checkPositions(result.session, world);
  }
}

TEST_CASE("a player starts at the last start of its number, not at a voodoo doll's") {
  const world::World& world = worldOf(world::kFreedoom2Path, "MAP20");
  const world::Thing* last = nullptr;
  int ones = 0;
  for (const world::Thing& thing : world.map.things) {
    if (thing.type != 1) continue;
    last = &thing;
    ++ones;
  }
  REQUIRE(ones > 1);  // MAP20 shuts a voodoo doll in a closet
  const auto result =
      sim::simulate(scenarioFor("MAP20", sim::Mode::kCoop, 20, 1), world, "freedoom2.wad");
  const Entity& green = result.session.entities[result.session.findEntity("green")];
  CHECK(green.initial.x == last->x);
  CHECK(green.initial.y == last->y);
  Tally t = tally(result.session);
  CHECK(t.zonesOf["green"].size() >= 2);
}

TEST_CASE("deathmatch players frag each other and come back after dying") {
  const world::World& world = worldOf(world::kFreedoom2Path, "MAP07");
  int kills = 0, playerSpawns = 0, beats = 0;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    auto scenario = scenarioFor("MAP07", sim::Mode::kDeathmatch, 120, seed);
    scenario.monsters = false;
    const auto result = sim::simulate(scenario, world, "freedoom2.wad");
    for (const Tick& tick : result.session.ticks) {
      for (const Event& event : tick.events) {
        kills += event.kind == "kill";
        playerSpawns +=
            event.kind == "spawn" && result.session.entities[event.a].entityClass == "player";
      }
    }
    for (const auto& beat : result.truth) beats += beat.kind == "kill";
  }
  CHECK(kills >= 3);
  CHECK(playerSpawns >= 3);
  CHECK(beats == kills);  // every frag is a key beat of the killer
}

TEST_CASE("the key beats name what each player did") {
  const world::World& world = worldOf(world::kFreedoom2Path, "MAP01");
  const auto result =
      sim::simulate(scenarioFor("MAP01", sim::Mode::kCoop, 60, 1), world, "freedoom2.wad");
  std::set<std::string> kinds;
  for (const auto& beat : result.truth) {
    kinds.insert(beat.kind);
    CHECK((beat.player == "green" || beat.player == "blue"));
    CHECK(beat.tick > 0);
  }
  CHECK(kinds.count("kill"));
  CHECK(kinds.count("conversation"));
}

// Every map of both WADs: a short cooperative session with the monsters and a short
// deathmatch, each sound (positions on a floor inside a sector), written as a log that reads
// back the same, with players that get somewhere or fight.
static void playEveryMap(const char* wadPath) {
  const world::Wad wad = world::Wad::open(wadPath);
  for (const std::string& map : world::mapNames(wad)) {
    const world::World world = world::loadWorld(wad, map);
    for (const sim::Mode mode : {sim::Mode::kCoop, sim::Mode::kDeathmatch}) {
      INFO(wadPath << " " << map << " " << sim::modeName(mode));
      auto scenario = scenarioFor(map, mode, 20, 11);
      scenario.monsters = mode == sim::Mode::kCoop;
      const auto result = sim::simulate(scenario, world, "w.wad");
      checkPositions(result.session, world);
      const std::string text = written(result.session);
      CHECK(firstDifference(written(parseSession(text, "simulated.xml")), text) == "");
      const auto last = Replay(result.session, 64).stateAt(result.session.lastTick());
      double farthest = 0;
      for (size_t e = 0; e < last.size(); ++e) {
        const Entity& entity = result.session.entities[e];
        if (entity.entityClass != "player") continue;
        farthest = std::max(farthest,
                            std::hypot(last[e].x - entity.initial.x, last[e].y - entity.initial.y));
      }
      // Either they got somewhere or they were in a fight where they stood.
      const Tally t = tally(result.session);
      int shots = 0;
      for (const auto& [id, fired] : t.firedBy) shots += fired;
      CHECK((farthest > 64 || shots > 0));
    }
  }
}

TEST_CASE("every map of Freedoom: Phase 1 plays, in both modes") {
  playEveryMap(world::kFreedoom1Path);
}

TEST_CASE("every map of Freedoom: Phase 2 plays, in both modes") {
  playEveryMap(world::kFreedoom2Path);
}
