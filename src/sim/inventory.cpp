// Inventory: pickups applied to players, weapon choice, and items taken and coming back.
#include "sim/inventory.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <string>

#include "sim/angles.h"
#include "sim/chatter.h"
#include "sim/game.h"

namespace gamecomic::sim {
namespace {

constexpr int kItemRespawnTics = 30 * kTicsPerSecond;  // deathmatch: how long an item is gone

}  // namespace

bool takes(Actor& actor, const Pickup& pickup, int tick) {
  Inventory& inventory = actor.player.inventory;
  bool used = false;
  if (pickup.weapon && !inventory.weapons.count(pickup.weapon->name)) {
    inventory.weapons.insert(pickup.weapon->name);
    if (pickup.weapon->rank > inventory.weapon->rank) inventory.weapon = pickup.weapon;
    used = true;
  }
  if (pickup.ammo != Ammo::kNone) {
    int& ammo = inventory.ammoOf(pickup.ammo);
    if (ammo < kAmmoLimit) {
      ammo = std::min(kAmmoLimit, ammo + pickup.ammoAmount);
      used = true;
    }
  }
  if (pickup.health > 0 && actor.health < pickup.healthLimit) {
    actor.health = std::min(pickup.healthLimit, actor.health + pickup.health);
    used = true;
  }
  if (pickup.armor > 0) {
    if (pickup.armorLimit > 0 && actor.armor < pickup.armorLimit) {
      actor.armor = std::min(pickup.armorLimit, actor.armor + pickup.armor);
      actor.armorFactor = std::max(actor.armorFactor, pickup.armorFactor);
      used = true;
    } else if (pickup.armorLimit == 0 && actor.armor < pickup.armor) {
      actor.armor = pickup.armor;
      actor.armorFactor = pickup.armorFactor;
      used = true;
    }
  }
  if (pickup.shieldSeconds > 0) {
    actor.shieldUntil = tick + pickup.shieldSeconds * kTicsPerSecond;
    actor.invulnerable = pickup.invulnerable;
    used = true;
  }
  if (pickup.key && inventory.keys.insert(std::string(pickup.kind)).second) used = true;
  return used;
}

void chooseWeapon(Inventory& inventory, double distance) {
  const Weapon* best = &fist();
  for (const auto name : inventory.weapons) {
    const Weapon* weapon = weaponNamed(name);
    if (!weapon || !inventory.canUse(*weapon)) continue;
    if (weapon->splashRadius > 0 && distance < weapon->splashRadius + 32) continue;
    if (weapon->melee && distance > 96 && best != &fist()) continue;
    if (weapon->rank > best->rank) best = weapon;
  }
  inventory.weapon = best;
}

void pickUpItems(Game& game, int playerIndex) {
  Actor& actor = game.actors[playerIndex];
  for (Item& item : game.items) {
    if (!item.present) continue;
    if (glm::distance(flat(actor.pos), flat(item.pos)) > kPickupReach) continue;
    if (std::abs(actor.pos.z - item.pos.z) > 32) continue;
    if (!takes(actor, *item.pickup, game.tick)) continue;
    item.present = false;
    if (game.scenario.mode == Mode::kDeathmatch) item.respawnAt = game.tick + kItemRespawnTics;
    game.logger.event("pickup", actor.entity, item.entity);
    EntityState gone = game.result.session.entities[item.entity].initial;
    gone.present = false;
    game.logger.update(item.entity, gone);
    if (item.pickup->shieldSeconds > 0) {
      game.logger.event("shield", actor.entity).on = true;
      game.beat(playerIndex, "powerup", item.entity, std::string(item.kind->name));
      talk(game, playerIndex, game.partnerOf(playerIndex), Situation::kShielded, "");
    }
    if (item.pickup->weapon && item.pickup->weapon->rank > actor.player.inventory.weapon->rank) {
      talk(game, playerIndex, game.partnerOf(playerIndex), Situation::kNewWeapon,
           std::string(item.kind->name));
    }
    if (actor.player.route.goalItem == item.entity) actor.player.route.replanAt = game.tick;
  }
}

void updateShields(Game& game) {
  for (Actor& actor : game.actors) {
    if (actor.shieldUntil == game.tick) {
      game.logger.event("shield", actor.entity).on = false;
      actor.invulnerable = false;
    }
  }
}

void respawnItems(Game& game) {
  for (Item& item : game.items) {
    if (item.present || item.respawnAt != game.tick) continue;
    item.present = true;
    game.logger.event("spawn", item.entity);
    game.logger.update(item.entity, game.result.session.entities[item.entity].initial);
  }
}

}  // namespace gamecomic::sim
