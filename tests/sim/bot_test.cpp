// The bot: what it wants, the goals it picks, how it walks its path, fights and comes back.
#include "sim/bot.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include "sim/small_world.h"

namespace gamecomic::sim {
namespace {

using testing::addMonster;
using testing::addPlayer;
using testing::eventsOfKind;
using testing::smallWorld;
using testing::twoPlayers;

Item itemOf(std::string_view kind, glm::dvec2 at, int entity) {
  Item item;
  item.entity = entity;
  item.kind = world::thingKindNamed(kind);
  item.pickup = pickupFor(kind);
  item.pos = glm::dvec3(at, 0);
  return item;
}

TEST_CASE("a hurt bot wants a medikit, and a cautious one sooner than a steady one") {
  Scenario scenario = twoPlayers();
  scenario.players[1].personality = Personality::kCautious;
  Game game(scenario, smallWorld());
  const int steady = addPlayer(game, 0, {200, 470});
  const int cautious = addPlayer(game, 1, {200, 300});
  const Item medikit = itemOf("medikit", {400, 470}, 99);
  game.actors[steady].health = game.actors[cautious].health = 70;
  CHECK_FALSE(wants(game.actors[steady], medikit));
  CHECK(wants(game.actors[cautious], medikit));
  game.actors[steady].health = 50;
  CHECK(wants(game.actors[steady], medikit));
}

TEST_CASE("a bot wants a weapon it lacks and ammunition only when running low") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  Actor& bot = game.actors[green];
  CHECK(wants(bot, itemOf("shotgun", {0, 0}, 1)));
  CHECK_FALSE(wants(bot, itemOf("clip", {0, 0}, 2)));  // 50 bullets are enough
  bot.player.inventory.ammoOf(Ammo::kBullets) = 10;
  CHECK(wants(bot, itemOf("clip", {0, 0}, 2)));
}

TEST_CASE("bots walk at the speed of their personality") {
  Scenario scenario = twoPlayers();
  scenario.players[0].personality = Personality::kReckless;
  scenario.players[1].personality = Personality::kCautious;
  Game game(scenario, smallWorld());
  CHECK(moveSpeed(game.actors[addPlayer(game, 0, {200, 470})]) == 11);
  CHECK(moveSpeed(game.actors[addPlayer(game, 1, {200, 300})]) == 8);
}

TEST_CASE("a bot plans a path around the pillar to the far side of the room") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 256});
  REQUIRE(planTo(game, game.actors[green], {800, 256, 0}));
  const Route& route = game.actors[green].player.route;
  CHECK(route.path.size() >= 2);
  CHECK(route.step == 0);
}

TEST_CASE("a hurt bot makes for the medikit nearby") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  game.actors[green].health = 40;
  game.items.push_back(itemOf("medikit", {400, 470}, 42));
  chooseGoal(game, green);
  const Route& route = game.actors[green].player.route;
  CHECK(route.goalItem == 42);
  CHECK(route.replanAt == 4 * kTicsPerSecond);
}

TEST_CASE("a zone whose middle no path reaches is noted apart from the items out of reach") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  Route& route = game.actors[green].player.route;
  route.unreachableItems = {0};  // an item whose entity has the zone's number
  chooseGoal(game, green);
  CHECK(route.goalZone == -1);
  CHECK(route.unreachableZones == std::set<int>{0});  // the room's middle is in the pillar
  CHECK(route.unreachableItems == std::set<int>{0});
  CHECK_FALSE(route.path.empty());  // it wanders somewhere instead
}

TEST_CASE("a bot walks its path toward its goal") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  const glm::dvec3 goal(800, 470, 0);
  REQUIRE(planTo(game, game.actors[green], goal));
  const double before = glm::distance(game.actors[green].pos, goal);
  for (int t = 1; t <= 20; ++t) {
    game.tick = t;
    followPath(game, green, moveSpeed(game.actors[green]));
  }
  CHECK(glm::distance(game.actors[green].pos, goal) < before - 100);
}

TEST_CASE("a bot that sees a monster in front of it fires at it") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470}, 0);
  const int imp = addMonster(game, "imp", {500, 470});
  game.actors[green].seeing = {imp};
  game.tick = 10;
  thinkPlayer(game, green);
  CHECK(game.actors[green].player.fighting == imp);
  CHECK(game.actors[green].player.lastFiredTick == 10);
  game.logger.finish();
  CHECK(eventsOfKind(game.result.session, "shoot") == 1);
}

TEST_CASE("a bot gives up on an enemy it has not hit for eight seconds") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470}, 0);
  const int imp = addMonster(game, "imp", {500, 470});
  PlayerState& player = game.actors[green].player;
  player.fighting = imp;
  player.lastHitTick = 0;
  game.actors[green].seeing = {imp};
  game.tick = 8 * kTicsPerSecond + 1;
  game.actors[green].cooldown = 5;
  thinkPlayer(game, green);
  CHECK(player.fighting == -1);
  CHECK(player.ignoreUntil[imp] == game.tick + 12 * kTicsPerSecond);
}

TEST_CASE("a dead player comes back at its start with a pistol and 50 bullets") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  Actor& actor = game.actors[green];
  actor.player.start = {100, 100, 0};
  actor.player.startAngle = 90;
  actor.alive = false;
  actor.health = -20;
  actor.armor = 30;
  actor.player.inventory.weapons.insert("shotgun");
  actor.player.inventory.weapon = weaponNamed("shotgun");
  actor.player.inventory.ammoOf(Ammo::kShells) = 12;
  respawn(game, green);
  CHECK(actor.alive);
  CHECK(actor.health == 100);
  CHECK(actor.armor == 0);
  CHECK(actor.pos == glm::dvec3(100, 100, 0));
  CHECK(actor.angle == 90);
  CHECK(actor.player.inventory.weapon == &pistol());
  CHECK_FALSE(actor.player.inventory.weapons.count("shotgun"));
  CHECK(actor.player.inventory.ammoOf(Ammo::kShells) == 0);
  CHECK(actor.player.inventory.ammoOf(Ammo::kBullets) == 50);
  game.logger.finish();
  CHECK(eventsOfKind(game.result.session, "spawn") == 1);
}

}  // namespace
}  // namespace gamecomic::sim
