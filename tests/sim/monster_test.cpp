// The monster: waking, attacking with what the arsenal gives it, and chasing.
#include "sim/monster.h"

#include <catch2/catch.hpp>

#include "sim/small_world.h"

namespace gamecomic::sim {
namespace {

using testing::addMonster;
using testing::addPlayer;
using testing::smallWorld;
using testing::twoPlayers;

// The damage of each hit event in the session.
std::vector<int> hits(const Session& session) {
  std::vector<int> damage;
  for (const Tick& tick : session.ticks) {
    for (const Event& event : tick.events) {
      if (event.kind == "hit") damage.push_back(static_cast<int>(*event.damage));
    }
  }
  return damage;
}

TEST_CASE("the arsenal gives monster bullets 3 times 1 to 5 and projectiles a roll of 1 to 8") {
  for (const char* kind : {"zombieman", "shotgun guy", "spider mastermind"}) {
    CHECK(monsterAttack(kind).hitscanUnit == 3);
    CHECK(monsterAttack(kind).hitscanRolls == 5);
  }
  CHECK(monsterAttack("imp").projectileUnit == 3);
  CHECK(monsterAttack("imp").projectileRolls == 8);
  CHECK(monsterAttack("cyberdemon").projectileUnit == 20);
}

TEST_CASE("a monster wakes with its target and waits 10 to 30 tics before it attacks") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  const int imp = addMonster(game, "imp", {600, 470});
  wake(game, imp, green);
  CHECK(game.actors[imp].monster.awake);
  CHECK(game.actors[imp].monster.target == green);
  CHECK(game.actors[imp].cooldown >= 10);
  CHECK(game.actors[imp].cooldown <= 30);
}

TEST_CASE("a demon next to its target bites it for 4 times 1 to 10") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  const int demon = addMonster(game, "demon", {260, 470}, 90);
  Actor& monster = game.actors[demon];
  monster.monster.awake = true;
  monster.monster.target = green;
  monster.seeing = {green};
  thinkMonster(game, demon);
  CHECK(monster.angle == 180);
  CHECK(monster.cooldown >= 15);
  CHECK(monster.cooldown <= 30);
  game.logger.finish();
  const std::vector<int> damage = hits(game.result.session);
  REQUIRE(damage.size() == 1);
  CHECK(damage[0] % 4 == 0);
  CHECK(damage[0] >= 4);
  CHECK(damage[0] <= 40);
  CHECK(game.actors[green].health == 100 - damage[0]);
}

TEST_CASE("a zombieman's bullets hurt by multiples of 3 up to 15") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  const int zombie = addMonster(game, "zombieman", {400, 470}, 180);
  Actor& monster = game.actors[zombie];
  monster.monster.awake = true;
  monster.monster.target = green;
  monster.seeing = {green};
  for (int t = 1; t <= 400; ++t) {
    game.tick = t;
    monster.cooldown = 0;
    monster.pos = {400, 470, 0};
    game.actors[green].health = 100;
    thinkMonster(game, zombie);
  }
  game.logger.finish();
  const std::vector<int> damage = hits(game.result.session);
  REQUIRE(damage.size() > 3);
  for (const int d : damage) {
    CHECK(d % 3 == 0);
    CHECK(d >= 3);
    CHECK(d <= 15);
  }
}

TEST_CASE("a monster that does not see its target chases it") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {900, 60});
  const int imp = addMonster(game, "imp", {100, 60});
  Actor& monster = game.actors[imp];
  monster.monster.awake = true;
  monster.monster.target = green;
  for (int t = 1; t <= 10; ++t) thinkMonster(game, imp);
  CHECK(monster.pos.x > 100 + 10 * 4);  // an imp walks 8 * 0.4 + 1 units a tic
  CHECK(monster.pos.y == Approx(60));
  CHECK(monster.monster.moveDir == 0);
}

TEST_CASE("a monster whose target died turns to the nearest living player") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  const int blue = addPlayer(game, 1, {700, 470});
  const int imp = addMonster(game, "imp", {600, 470});
  game.actors[green].alive = false;
  game.actors[imp].monster.awake = true;
  game.actors[imp].monster.target = green;
  CHECK(nearestPlayer(game, game.actors[imp]) == blue);
  thinkMonster(game, imp);
  CHECK(game.actors[imp].monster.target == blue);
}

}  // namespace
}  // namespace gamecomic::sim
