// Inventory: items lying on the map, what picking one up gives (as the arsenal's pickup
// table says), and the weapon a bot holds for a distance.
#pragma once

#include <glm/vec3.hpp>

#include "sim/actor.h"
#include "sim/arsenal.h"
#include "world/things.h"

namespace gamecomic::sim {

struct Game;

inline constexpr double kPickupReach = 32;
inline constexpr int kAmmoLimit = 200;

struct Item {
  int entity = -1;
  const world::ThingKind* kind = nullptr;
  const Pickup* pickup = nullptr;
  glm::dvec3 pos{0, 0, 0};
  bool present = true;
  int respawnAt = -1;
};

// Applies a pickup to a player at tick; false when the player has no use for it (Doom leaves
// such items lying).
bool takes(Actor& actor, const Pickup& pickup, int tick);
// Takes up the best weapon it can use at that distance: no splash weapon close up, fists or
// a chainsaw only close up or when nothing else is left.
void chooseWeapon(Inventory& inventory, double distance);

// The player picks up what lies in reach and is of use.
void pickUpItems(Game& game, int playerIndex);
// Ends the power-ups that run out this tic.
void updateShields(Game& game);
// Deathmatch: items taken a while ago come back.
void respawnItems(Game& game);

}  // namespace gamecomic::sim
