// The camera solver on a real spot of Freedoom's MAP01: walls around the subject, the 180°
// rule, first-person cameras, determinism.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <set>

#include "director/camera_solver.h"
#include "render/gl_context.h"
#include "render/session_views.h"
#include "render/world_scene.h"
#include "world/world.h"

namespace gamecomic::director {
namespace {

namespace fs = std::filesystem;

// Freedoom is a dependency (./run.sh installs it): without it these tests fail, never pass.
#define REQUIRE_FREEDOOM(map) \
  if (!(map)) FAIL(kFreedoom2.string() << " is not installed (Debian package freedoom)")

const fs::path kFreedoom2 = "/usr/share/games/doom/freedoom2.wad";

struct Map01 {
  world::World world;
  glm::dvec3 start{0.0};  // player 1's start, on the floor
  double startAngle = 0;
};

render::GlContext& context() {
  static render::GlContext context;
  return context;
}

Map01* map01() {
  static std::unique_ptr<Map01> map = [] {
    std::unique_ptr<Map01> loaded;
    if (!fs::exists(kFreedoom2)) return loaded;
    loaded = std::make_unique<Map01>();
    loaded->world = world::loadWorld(kFreedoom2, "MAP01");
    for (const world::Thing& thing : loaded->world.map.things) {
      if (thing.type != 1) continue;
      loaded->start = {thing.x, thing.y,
                       loaded->world.spatial.floorAt({thing.x, thing.y}).value_or(0)};
      loaded->startAngle = thing.angle;
      break;
    }
    return loaded;
  }();
  return map.get();
}

// Green at player 1's start and an imp `ahead` units in front of it; at tick 10 * k the imp has
// gone k / 8 of the way round green, staying `ahead` away, wherever the map lets it stand.
Session sessionAround(const Map01& map, double ahead) {
  Session session;
  session.source = "solver-test.xml";
  session.world = {"doom", "freedoom2.wad", "", "MAP01", {}};
  Entity green;
  green.id = "green";
  green.entityClass = "player";
  green.name = "Green";
  green.color = "green";
  green.initial.x = map.start.x;
  green.initial.y = map.start.y;
  green.initial.z = map.start.z;
  green.initial.angle = map.startAngle;
  green.initial.health = 100;
  Entity imp;
  imp.id = "m1";
  imp.entityClass = "monster";
  imp.kind = "imp";
  imp.initial = green.initial;
  imp.initial.angle = std::fmod(map.startAngle + 180, 360);
  session.entities = {green, imp};
  for (int k = 0; k <= 8; ++k) {
    const double angle = (map.startAngle + 45.0 * k) * std::numbers::pi / 180;
    double reach = ahead;
    glm::dvec2 at{};
    for (; reach > 16; reach -= 8) {
      at = glm::dvec2(map.start) + reach * glm::dvec2(std::cos(angle), std::sin(angle));
      if (map.world.spatial.fits({at.x, at.y, map.start.z}, {}) &&
          map.world.spatial.lineOfSight(map.start + glm::dvec3(0, 0, 32),
                                        {at.x, at.y, map.start.z + 32}))
        break;
    }
    Tick tick;
    tick.t = 10 * (k + 1);
    Change change;
    change.entity = 1;
    change.mark(Attribute::kX);
    change.mark(Attribute::kY);
    change.mark(Attribute::kZ);
    change.values.x = at.x;
    change.values.y = at.y;
    change.values.z = map.world.spatial.floorAt(at).value_or(map.start.z);
    tick.changes.push_back(change);
    session.ticks.push_back(tick);
  }
  return session;
}

FrameDirective frameOf(int tick, const std::string& main, const std::string& secondary, Shot shot) {
  FrameDirective frame;
  frame.tick = tick;
  frame.idiom = "test";
  frame.main = main;
  if (!secondary.empty()) frame.secondary.push_back(secondary);
  frame.shot = shot;
  frame.description = "a test frame";
  return frame;
}

TEST_CASE("with walls around the subject the solver still finds a camera that sees it") {
  Map01* map = map01();
  REQUIRE_FREEDOOM(map);
  const Session session = sessionAround(*map, 96);
  render::SessionViews views(map->world, session, context());
  CameraSolver solver(map->world, session, views);
  for (Shot shot : {Shot::kMedium, Shot::kLong, Shot::kWide}) {
    INFO("shot " << shotName(shot));
    SceneMemory memory;
    memory.pov = "green";
    const CameraSolution solution = solver.solve(frameOf(10, "green", "", shot), memory, {});
    REQUIRE(solution.candidates.size() == 18);
    int blocked = 0;
    for (const CandidateCamera& candidate : solution.candidates)
      if (candidate.advanced || !candidate.usable) ++blocked;
    CHECK(blocked > 0);  // the walls are in the way of some
    const CandidateCamera& chosen = solution.candidates[static_cast<size_t>(solution.chosen)];
    CHECK(chosen.usable);
    CHECK_FALSE(chosen.blind);
    CHECK(chosen.mainPixels > 0);
    CHECK(solution.pose.mainPixels == chosen.mainPixels);
    CHECK(
        map->world.spatial.lineOfSight(chosen.camera.position, map->start + glm::dvec3(0, 0, 32)));
    const int sector = map->world.spatial.sectorAt(glm::dvec2(chosen.camera.position));
    REQUIRE(sector >= 0);
    CHECK(chosen.camera.position.z > map->world.spatial.heights(sector).floor);
    CHECK(chosen.camera.position.z < map->world.spatial.heights(sector).ceiling);
  }
}

TEST_CASE("the camera keeps one side of the 180 degree line within a scene") {
  Map01* map = map01();
  REQUIRE_FREEDOOM(map);
  const Session session = sessionAround(*map, 120);
  render::SessionViews views(map->world, session, context());
  CameraSolver solver(map->world, session, views);
  SceneMemory memory;
  memory.pov = "green";
  const Replay replay(session);
  std::set<int> sides;
  for (int k = 0; k < 8; ++k) {
    const bool greenFirst = k % 2 == 0;
    const FrameDirective frame = frameOf(10 * (k + 1), greenFirst ? "green" : "m1",
                                         greenFirst ? "m1" : "green", Shot::kMedium);
    const CameraSolution solution = solver.solve(frame, memory, {});
    const std::vector<EntityState> state = replay.stateAt(frame.tick);
    const glm::dvec2 a{state[0].x, state[0].y}, b{state[1].x, state[1].y};
    const glm::dvec2 c(solution.camera.position);
    const double cross = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    INFO("tick " << frame.tick);
    REQUIRE(std::abs(cross) > 1e-6);
    sides.insert(cross > 0 ? 1 : -1);
    int offSide = 0;
    for (const CandidateCamera& candidate : solution.candidates) offSide += candidate.offSide;
    if (k > 0) CHECK(offSide > 0);  // the rule removed some
  }
  CHECK(sides.size() == 1);
  CHECK(memory.sides.count("green|m1") == 1);
}

TEST_CASE("a first-person camera is at the eyes, looking where the entity faces") {
  Map01* map = map01();
  REQUIRE_FREEDOOM(map);
  const Session session = sessionAround(*map, 96);
  render::SessionViews views(map->world, session, context());
  CameraSolver solver(map->world, session, views);
  SceneMemory memory;
  const CameraSolution solution =
      solver.solve(frameOf(80, "green", "m1", Shot::kFirstPerson), memory, {});  // the imp ahead
  REQUIRE(solution.candidates.size() == 1);
  CHECK_FALSE(solution.outsideTheEyes);
  CHECK(solution.camera.position.x == Approx(map->start.x));
  CHECK(solution.camera.position.y == Approx(map->start.y));
  CHECK(solution.camera.position.z == Approx(map->start.z + kPlayerEyeHeight));
  CHECK(solution.camera.yaw == Approx(map->startAngle));
  CHECK(solution.camera.pitch == Approx(0));
}

TEST_CASE("the same frame gets the same camera every time") {
  Map01* map = map01();
  REQUIRE_FREEDOOM(map);
  const Session session = sessionAround(*map, 96);
  render::SessionViews views(map->world, session, context());
  CameraSolver solver(map->world, session, views);
  SceneMemory first, second;
  const FrameDirective frame = frameOf(30, "m1", "green", Shot::kLong);
  const CameraPose a = solver.solve(frame, first, {}).pose;
  const CameraPose b = solver.solve(frame, second, {}).pose;
  CHECK(a == b);
}

TEST_CASE("a frame naming an entity the session lacks is an input error") {
  Map01* map = map01();
  REQUIRE_FREEDOOM(map);
  const Session session = sessionAround(*map, 96);
  render::SessionViews views(map->world, session, context());
  CameraSolver solver(map->world, session, views);
  SceneMemory memory;
  CHECK_THROWS_WITH(solver.solve(frameOf(10, "m99", "", Shot::kMedium), memory, {"d.xml", 0}),
                    Catch::Contains("d.xml") && Catch::Contains("'m99'"));
}

}  // namespace
}  // namespace gamecomic::director
