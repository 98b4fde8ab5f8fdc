// Inventory: pickups as the arsenal's table gives them, weapon choice, and items taken from
// the map and coming back.
#include "sim/inventory.h"

#include <catch2/catch.hpp>

#include "sim/small_world.h"

namespace gamecomic::sim {
namespace {

using testing::addPlayer;
using testing::eventsOfKind;
using testing::smallWorld;
using testing::twoPlayers;

const Pickup& pickup(std::string_view kind) { return *pickupFor(kind); }

TEST_CASE("ammunition is added up to the limit, and a full player leaves it lying") {
  Actor actor;
  actor.player.inventory.ammoOf(Ammo::kBullets) = 195;
  CHECK(takes(actor, pickup("box of bullets"), 0));
  CHECK(actor.player.inventory.ammoOf(Ammo::kBullets) == kAmmoLimit);
  CHECK_FALSE(takes(actor, pickup("clip"), 0));
  CHECK(actor.player.inventory.ammoOf(Ammo::kBullets) == kAmmoLimit);
}

TEST_CASE("green armour gives 100 points that take a third, blue 200 that take half") {
  Actor actor;
  CHECK(takes(actor, pickup("green armor"), 0));
  CHECK(actor.armor == 100);
  CHECK(actor.armorFactor == Approx(1.0 / 3));
  CHECK(takes(actor, pickup("blue armor"), 0));
  CHECK(actor.armor == 200);
  CHECK(actor.armorFactor == 0.5);
  CHECK_FALSE(takes(actor, pickup("green armor"), 0));
  CHECK(actor.armor == 200);
}

TEST_CASE("an armour bonus adds a point up to 200 and keeps the better factor") {
  Actor actor;
  actor.armor = 150;
  actor.armorFactor = 0.5;
  CHECK(takes(actor, pickup("armor bonus"), 0));
  CHECK(actor.armor == 151);
  CHECK(actor.armorFactor == 0.5);
  actor.armor = 200;
  CHECK_FALSE(takes(actor, pickup("armor bonus"), 0));
}

TEST_CASE("a medikit heals up to 100 and a soulsphere up to 200") {
  Actor actor;
  actor.health = 95;
  CHECK(takes(actor, pickup("medikit"), 0));
  CHECK(actor.health == 100);
  CHECK_FALSE(takes(actor, pickup("medikit"), 0));
  CHECK(takes(actor, pickup("soulsphere"), 0));
  CHECK(actor.health == 200);
}

TEST_CASE("a new weapon is held at once when it ranks higher, with its ammunition") {
  Actor actor;
  CHECK(takes(actor, pickup("shotgun"), 0));
  const Inventory& inventory = actor.player.inventory;
  CHECK(inventory.weapons.count("shotgun"));
  CHECK(inventory.weapon == weaponNamed("shotgun"));
  CHECK(inventory.ammoOf(Ammo::kShells) == 8);
  CHECK(takes(actor, pickup("chainsaw"), 0));
  CHECK(inventory.weapon == weaponNamed("shotgun"));  // the chainsaw ranks lower
}

TEST_CASE("invulnerability shields its holder for 30 seconds from the tick it is taken") {
  Actor actor;
  CHECK(takes(actor, pickup("invulnerability"), 10));
  CHECK(actor.shieldUntil == 10 + 30 * kTicsPerSecond);
  CHECK(actor.invulnerable);
  CHECK(takes(actor, pickup("partial invisibility"), 20));
  CHECK_FALSE(actor.invulnerable);
}

TEST_CASE("a key is taken once") {
  Actor actor;
  CHECK(takes(actor, pickup("blue keycard"), 0));
  CHECK(actor.player.inventory.keys.count("blue keycard"));
  CHECK_FALSE(takes(actor, pickup("blue keycard"), 0));
}

TEST_CASE("a bot keeps its rocket launcher for enemies beyond the splash") {
  Inventory inventory;
  inventory.ammoOf(Ammo::kBullets) = 50;
  inventory.weapons.insert("rocket launcher");
  inventory.ammoOf(Ammo::kRockets) = 5;
  chooseWeapon(inventory, 100);
  CHECK(inventory.weapon == &pistol());
  chooseWeapon(inventory, 500);
  CHECK(inventory.weapon == weaponNamed("rocket launcher"));
}

TEST_CASE("a bot out of ammunition takes its fists") {
  Inventory inventory;
  chooseWeapon(inventory, 300);
  CHECK(inventory.weapon == &fist());
}

// An item of that kind on the floor at `at`; its index in the game's items.
size_t placeItem(Game& game, std::string_view kind, glm::dvec2 at) {
  Item item;
  item.kind = world::thingKindNamed(kind);
  item.pickup = pickupFor(kind);
  item.pos = glm::dvec3(at, 0);
  Entity entity;
  entity.id = "i" + std::to_string(game.items.size());
  entity.entityClass = "item";
  entity.kind = std::string(kind);
  entity.initial.x = at.x;
  entity.initial.y = at.y;
  item.entity = game.logger.addEntity(entity);
  game.items.push_back(item);
  return game.items.size() - 1;
}

TEST_CASE("a player picks up what lies in reach and leaves what lies farther") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  const size_t near = placeItem(game, "clip", {220, 470});
  const size_t far = placeItem(game, "shotgun shells", {260, 470});
  game.logger.beginTick(1);
  pickUpItems(game, green);
  CHECK_FALSE(game.items[near].present);
  CHECK(game.items[near].respawnAt == -1);  // items come back in a deathmatch only
  CHECK(game.items[far].present);
  CHECK(game.actors[green].player.inventory.ammoOf(Ammo::kBullets) == 60);
  game.logger.finish();
  CHECK(eventsOfKind(game.result.session, "pickup") == 1);
  const Change& gone = game.result.session.ticks.at(0).changes.at(0);
  CHECK(gone.entity == game.items[near].entity);
  CHECK_FALSE(gone.values.present);
}

TEST_CASE("in a deathmatch an item picked up comes back 30 seconds later") {
  const Scenario scenario = twoPlayers(Mode::kDeathmatch);
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  const size_t clip = placeItem(game, "clip", {200, 470});
  game.tick = 100;
  pickUpItems(game, green);
  REQUIRE(game.items[clip].respawnAt == 100 + 30 * kTicsPerSecond);
  game.tick = 101;
  respawnItems(game);
  CHECK_FALSE(game.items[clip].present);
  game.tick = 100 + 30 * kTicsPerSecond;
  respawnItems(game);
  CHECK(game.items[clip].present);
}

TEST_CASE("a power-up is logged as a shield that ends when it runs out") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  placeItem(game, "invulnerability", {200, 470});
  game.tick = 10;
  pickUpItems(game, green);
  REQUIRE(game.result.truth.size() == 1);
  CHECK(game.result.truth[0].kind == "powerup");
  CHECK(game.actors[green].invulnerable);
  game.tick = 10 + 30 * kTicsPerSecond;
  updateShields(game);
  CHECK_FALSE(game.actors[green].invulnerable);
  game.logger.finish();
  CHECK(eventsOfKind(game.result.session, "shield") == 2);
}

}  // namespace
}  // namespace gamecomic::sim
