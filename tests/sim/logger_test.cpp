// The Logger: a tic records only what changed beyond the log's precision, and empty tics are
// left out.
#include "sim/logger.h"

#include <catch2/catch.hpp>

namespace gamecomic::sim {
namespace {

Entity player(std::string id) {
  Entity entity;
  entity.id = std::move(id);
  entity.entityClass = "player";
  entity.initial.x = 100;
  entity.initial.y = 200;
  entity.initial.health = 100;
  entity.initial.weapon = "pistol";
  return entity;
}

TEST_CASE("the recorder logs only the attributes that changed") {
  Session session;
  Logger logger(session);
  const int green = logger.addEntity(player("green"));
  logger.beginTick(1);
  EntityState state = session.entities[green].initial;
  state.health = 90;
  logger.update(green, state);
  logger.finish();
  REQUIRE(session.ticks.size() == 1);
  CHECK(session.ticks[0].t == 1);
  REQUIRE(session.ticks[0].changes.size() == 1);
  const Change& change = session.ticks[0].changes[0];
  CHECK(change.entity == green);
  CHECK(change.changed == static_cast<uint16_t>(Attribute::kHealth));
  CHECK(change.values.health == 90);
}

TEST_CASE("a move of less than half a unit and a turn of less than two degrees are not logged") {
  Session session;
  Logger logger(session);
  const int green = logger.addEntity(player("green"));
  logger.beginTick(1);
  EntityState state = session.entities[green].initial;
  state.x += 0.3;
  state.angle = 1.4;
  logger.update(green, state);
  logger.beginTick(2);
  logger.finish();
  CHECK(session.ticks.empty());
}

TEST_CASE("a move is logged against what the log last said, not the last tic's small steps") {
  Session session;
  Logger logger(session);
  const int green = logger.addEntity(player("green"));
  EntityState state = session.entities[green].initial;
  for (int t = 1; t <= 3; ++t) {
    logger.beginTick(t);
    state.x += 0.2;  // 0.2, 0.4: too little; 0.6 at the third tic
    logger.update(green, state);
  }
  logger.finish();
  REQUIRE(session.ticks.size() == 1);
  CHECK(session.ticks[0].t == 3);
  CHECK(session.ticks[0].changes[0].changed == static_cast<uint16_t>(Attribute::kX));
  CHECK(session.ticks[0].changes[0].values.x == Approx(100.6));
}

TEST_CASE("angles are logged in whole degrees within 0 to 360") {
  Session session;
  Logger logger(session);
  const int green = logger.addEntity(player("green"));
  logger.beginTick(1);
  EntityState state = session.entities[green].initial;
  state.angle = 359.7;  // rounds to 360, which is 0: no turn
  logger.update(green, state);
  state.angle = -90.2;
  logger.update(green, state);
  logger.finish();
  REQUIRE(session.ticks.size() == 1);
  REQUIRE(session.ticks[0].changes.size() == 1);
  CHECK(session.ticks[0].changes[0].values.angle == 270);
}

TEST_CASE("an entity spawned during a tic is listed in that tic with its spawn tick") {
  Session session;
  Logger logger(session);
  logger.addEntity(player("green"));
  logger.beginTick(5);
  Entity fireball;
  fireball.id = "p1";
  fireball.entityClass = "projectile";
  const int index = logger.spawn(5, fireball);
  logger.event("shoot", 0).weapon = "pistol";
  logger.finish();
  REQUIRE(session.ticks.size() == 1);
  CHECK(session.ticks[0].spawned == std::vector<int>{index});
  CHECK(session.entities[index].spawnTick == 5);
  CHECK(session.entities[index].name == "p1");  // the id, as no name was given
  REQUIRE(session.ticks[0].events.size() == 1);
  CHECK(session.ticks[0].events[0].kind == "shoot");
  CHECK(session.ticks[0].events[0].b == -1);
}

}  // namespace
}  // namespace gamecomic::sim
