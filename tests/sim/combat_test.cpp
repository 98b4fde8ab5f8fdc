// Combat: armour and shields, wounds and deaths, shots and projectiles, with damage as the
// arsenal's tables give it.
#include "sim/combat.h"

#include <catch2/catch.hpp>

#include "sim/small_world.h"

namespace gamecomic::sim {
namespace {

using testing::addMonster;
using testing::addPlayer;
using testing::eventsOfKind;
using testing::smallWorld;
using testing::twoPlayers;

TEST_CASE("blue armour takes half of a blow and loses what it takes") {
  Actor victim;
  victim.armor = 100;
  victim.armorFactor = 0.5;
  CHECK(absorb(victim, 30, 0) == 15);
  CHECK(victim.armor == 85);
}

TEST_CASE("armour takes no more of a blow than it has left") {
  Actor victim;
  victim.armor = 5;
  victim.armorFactor = 0.5;
  CHECK(absorb(victim, 30, 0) == 25);
  CHECK(victim.armor == 0);
}

TEST_CASE("an invulnerable actor takes no damage while its shield lasts, armour untouched") {
  Actor victim;
  victim.armor = 50;
  victim.armorFactor = 0.5;
  victim.invulnerable = true;
  victim.shieldUntil = 100;
  CHECK(absorb(victim, 40, 99) == 0);
  CHECK(victim.armor == 50);
  CHECK(absorb(victim, 40, 100) == 20);  // the shield is over
}

TEST_CASE("a shield that is not invulnerability stops no damage") {
  Actor victim;
  victim.shieldUntil = 100;
  CHECK(absorb(victim, 40, 10) == 40);
}

TEST_CASE("a hurt monster wakes and turns on its attacker") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  const int imp = addMonster(game, "imp", {400, 470});
  hurt(game, imp, green, 5, "pistol");
  CHECK(game.actors[imp].health == 55);
  CHECK(game.actors[imp].monster.awake);
  CHECK(game.actors[imp].monster.target == green);
  game.logger.finish();
  REQUIRE(game.result.session.ticks.size() == 1);
  const Event& hit = game.result.session.ticks[0].events.at(0);
  CHECK(hit.kind == "hit");
  CHECK(hit.damage == 5);
  CHECK(hit.weapon == "pistol");
}

TEST_CASE("a kill is logged as kill and die and is a key beat of the killer") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  const int imp = addMonster(game, "imp", {400, 470});
  game.actors[green].seeing = {imp};
  game.tick = 50;
  hurt(game, imp, green, 100, "shotgun");
  CHECK_FALSE(game.actors[imp].alive);
  CHECK(game.actors[green].seeing.empty());
  game.logger.finish();
  CHECK(eventsOfKind(game.result.session, "kill") == 1);
  CHECK(eventsOfKind(game.result.session, "die") == 1);
  CHECK(eventsOfKind(game.result.session, "see") == 1);  // Green no longer sees it
  REQUIRE(game.result.truth.size() == 1);
  CHECK(game.result.truth[0].kind == "kill");
  CHECK(game.result.truth[0].player == "green");
  CHECK(game.result.truth[0].detail == "imp");
  CHECK(game.result.truth[0].tick == 50);
}

TEST_CASE("a player killed is a death beat and comes back after the respawn delay") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  const int imp = addMonster(game, "imp", {400, 470});
  game.actors[imp].monster.target = green;
  game.tick = 80;
  hurt(game, green, imp, 150, "imp fireball");
  CHECK_FALSE(game.actors[green].alive);
  CHECK(game.actors[green].player.respawnAt == 80 + kRespawnTics);
  CHECK(game.actors[imp].monster.target == -1);
  REQUIRE(game.result.truth.size() == 1);
  CHECK(game.result.truth[0].kind == "death");
  CHECK(game.result.truth[0].detail == "imp");
}

TEST_CASE("a player's shot uses its ammunition, waits the weapon's refire and is heard") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  const int imp = addMonster(game, "imp", {300, 470});
  game.tick = 20;
  fire(game, green, imp);
  const Actor& shooter = game.actors[green];
  CHECK(shooter.player.inventory.ammoOf(Ammo::kBullets) == 49);
  CHECK(shooter.cooldown == pistol().refire);
  CHECK(shooter.player.lastFiredTick == 20);
  CHECK(game.actors[imp].monster.awake);  // it heard the shot
  game.logger.finish();
  CHECK(eventsOfKind(game.result.session, "shoot") == 1);
}

TEST_CASE("fists do not reach an enemy across the room") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  const int imp = addMonster(game, "imp", {400, 470});
  game.actors[green].player.inventory.weapon = &fist();
  fire(game, green, imp);
  game.logger.finish();
  CHECK(eventsOfKind(game.result.session, "shoot") == 0);
  CHECK(game.actors[green].cooldown == 0);
}

TEST_CASE("an imp's fireball flies to its target and hurts it by 3 times 1 to 8") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  const int imp = addMonster(game, "imp", {300, 470}, 180);
  const MonsterAttack& attack = monsterAttack("imp");
  launch(game, imp, green,
         {attack.projectileSpeed, attack.projectileUnit, attack.projectileRolls, 0, "imp fireball",
          "imp fireball"});
  REQUIRE(game.projectiles.size() == 1);
  for (int t = 1; t <= 30 && !game.projectiles.empty(); ++t) {
    game.tick = t;
    game.logger.beginTick(t);
    moveProjectiles(game);
  }
  CHECK(game.projectiles.empty());
  const int damage = 100 - game.actors[green].health;
  CHECK(damage % 3 == 0);
  CHECK(damage >= 3);
  CHECK(damage <= 24);
  game.logger.finish();
  CHECK(eventsOfKind(game.result.session, "hit") == 1);
}

TEST_CASE("a rocket kills the zombieman it hits and its splash hurts a demon close by") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {100, 470});
  const int near = addMonster(game, "zombieman", {600, 470});
  const int far = addMonster(game, "demon", {600, 380});
  game.actors[green].player.inventory.weapons.insert("rocket launcher");
  game.actors[green].player.inventory.ammoOf(Ammo::kRockets) = 5;
  game.actors[green].player.inventory.weapon = weaponNamed("rocket launcher");
  fire(game, green, near);
  REQUIRE(game.projectiles.size() == 1);
  for (int t = 1; t <= 60 && !game.projectiles.empty(); ++t) {
    game.tick = t;
    game.logger.beginTick(t);
    moveProjectiles(game);
  }
  CHECK(game.actors[green].player.inventory.ammoOf(Ammo::kRockets) == 4);
  CHECK_FALSE(game.actors[near].alive);
  CHECK(game.actors[far].alive);
  CHECK(game.actors[far].health < 150);
}

}  // namespace
}  // namespace gamecomic::sim
