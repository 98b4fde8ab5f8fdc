// The trace mapper on a trace written here, without the engine: what each record becomes in
// the log.
#include "importer/mapper.h"

#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "importer/trace.h"
#include "world/wad.h"
#include "world/world.h"

namespace importer = gamecomic::importer;
namespace world = gamecomic::world;
using gamecomic::Event;
using gamecomic::Session;

namespace {

constexpr int kUnit = 65536;

const world::World& map01() {
  static const world::World world =
      world::loadWorld(world::kFreedoom2Path, "MAP01", world::Navigation::kSkipped);
  return world;
}

// A door of MAP01 that a player opens by hand: its sector and a line whose back it is.
std::pair<int, int> manualDoor(const world::World& world) {
  for (size_t line = 0; line < world.map.linedefs.size(); ++line) {
    const int sector = world.map.backSector(world.map.linedefs[line]);
    if (sector >= 0 && world.motions[static_cast<size_t>(sector)].door)
      return {sector, static_cast<int>(line)};
  }
  FAIL("MAP01 has no door");
  return {};
}

importer::ImportResult mapTrace(const std::string& trace) {
  importer::Demo demo;
  demo.inGame[0] = true;
  demo.tics = 4;
  importer::ImportResult result;
  importer::TraceMapper mapper(demo, map01(), result);
  std::istringstream lines(trace);
  std::string line;
  int number = 0;
  while (std::getline(lines, line) && mapper.take(importer::parseTraceLine(line, ++number))) {
  }
  REQUIRE(mapper.complete());
  mapper.finish();
  return result;
}

std::string describe(const Session& session, const Event& event) {
  std::string text = event.kind + " " + session.entities[static_cast<size_t>(event.a)].id;
  if (event.b >= 0) text += " " + session.entities[static_cast<size_t>(event.b)].id;
  if (!event.weapon.empty()) text += " " + event.weapon;
  if (event.damage) text += fmt::format(" {}", *event.damage);
  if (event.on) text += *event.on ? " on" : " off";
  return text;
}

}  // namespace

TEST_CASE("a trace's shots, hits, kill, pickup and door become the log's events") {
  const auto [door, line] = manualDoor(map01());
  const auto& rest = map01().map.sectors[static_cast<size_t>(door)];
  const std::string trace = fmt::format(
      "gctrace 1\n"
      "L 1 1 2 0 1 0 {sectors}\n"
      "T 0\n"
      "N 1 0 -1 PLAY 33557510\n"
      "M 1 {px} {py} 0 0 149 100\n"
      "P 0 1 100 0 1 0 0\n"
      "N 2 1 3004 POSS 4194310\n"  // MAP01's thing 4, a zombieman
      "M 2 {zx} {zy} 0 1073741824 174 20\n"
      "N 3 60 2011 STIM 8388609\n"  // its thing 86, a stimpack
      "M 3 {sx} {sy} 0 0 800 1000\n"
      "T 1\n"
      "U 1 0 0 {line}\n"
      "F 1 0 0 1\n"
      "D 2 1 1 15\n"
      "M 2 {zx} {zy} 0 1073741824 180 5\n"
      "S {door} {floor} {open}\n"
      "T 2\n"
      "A 2 1 0 0\n"
      "D 1 2 2 8\n"
      "P 0 1 92 0 1 0 0\n"
      "T 3\n"
      "D 2 1 1 10\n"
      "K 1 2 0 0\n"
      "M 2 {zx} {zy} 0 1073741824 190 -5\n"
      "S {door} {floor} {closed}\n"
      "T 4\n"
      "G 1 3 0 0\n"
      "R 3\n"
      "M 1 {sx} {sy} 0 0 149 92\n"
      "P 0 1 100 0 1 0 0\n"
      "E demo 4\n"
      "C 0 1 1 0 0 0 0 0\n",
      fmt::arg("sectors", map01().map.sectors.size()), fmt::arg("px", -192 * kUnit),
      fmt::arg("py", -160 * kUnit), fmt::arg("zx", 352 * kUnit), fmt::arg("zy", 224 * kUnit),
      fmt::arg("sx", -160 * kUnit), fmt::arg("sy", 32 * kUnit), fmt::arg("line", line),
      fmt::arg("door", door), fmt::arg("floor", rest.floorHeight * kUnit),
      fmt::arg("open", (rest.ceilingHeight + 64) * kUnit),
      fmt::arg("closed", rest.ceilingHeight * kUnit));
  const importer::ImportResult result = mapTrace(trace);
  const Session& session = result.session;

  REQUIRE(session.playerIds() == std::vector<std::string>{"green"});
  const int zombie = session.findEntity("m4");
  const int stimpack = session.findEntity("i86");
  REQUIRE(zombie >= 0);
  REQUIRE(stimpack >= 0);
  CHECK(session.entities[static_cast<size_t>(zombie)].kind == "zombieman");
  CHECK(session.entities[static_cast<size_t>(stimpack)].entityClass == "item");
  CHECK(session.entities[0].initial.weapon == "pistol");
  CHECK(session.entities[0].initial.x == -192);

  std::vector<std::string> events;
  for (const auto& tick : session.ticks) {
    for (const Event& event : tick.events) {
      if (event.kind != "see")
        events.push_back(fmt::format("{}: {}", tick.t, describe(session, event)));
    }
  }
  CHECK(events == std::vector<std::string>{"1: shoot green m4 pistol", "1: hit green m4 pistol 15",
                                           "1: door green on", "2: shoot m4 green bullets",
                                           "2: hit m4 green bullets 8", "3: hit green m4 pistol 10",
                                           "3: kill green m4 pistol", "3: die m4 green",
                                           "3: door green off", "4: pickup green i86"});

  REQUIRE(result.truth.size() == 1);
  CHECK(result.truth[0].kind == "kill");
  CHECK(result.truth[0].with == "m4");
  CHECK(result.truth[0].detail == "zombieman");
  CHECK(result.ending == "demo");
  CHECK(result.tics == 4);
  REQUIRE(result.engine.size() == 1);
  CHECK(result.engine[0].kills == 1);
}

TEST_CASE("a player's shot is aimed at whom its damage lands on a few tics later") {
  const std::string trace =
      "gctrace 1\nL 1 1 2 0 1 0 0\nT 0\n"
      "N 1 0 -1 PLAY 33557510\nM 1 -12582912 -10485760 0 0 149 100\nP 0 1 100 0 2 0 0\n"
      "N 2 1 3004 POSS 4194310\nM 2 23068672 14680064 0 1073741824 174 20\n"
      "T 1\nF 1 0 0 2\nT 2\nT 3\nD 2 1 1 12\nT 4\nE demo 4\nC 0 0 0 0 0 0 0 0\n";
  const importer::ImportResult result = mapTrace(trace);
  const Session& session = result.session;
  REQUIRE(!session.ticks.empty());
  const Event& shot = session.ticks.front().events.front();
  CHECK(shot.kind == "shoot");
  CHECK(shot.weapon == "shotgun");
  CHECK(shot.b == session.findEntity("m4"));
}
