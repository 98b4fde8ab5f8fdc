// Combat: a player's shot, projectiles in flight and their splash, and what a blow does
// (armour, shields, wounds, deaths); damage as the arsenal's tables give it.
#pragma once

#include <glm/vec3.hpp>
#include <string>

#include "sim/actor.h"

namespace gamecomic::sim {

struct Game;

inline constexpr int kRespawnTics = 105;  // a dead player comes back this much later

// What a projectile is when it is launched.
struct Missile {
  double speed = 10;  // units a tic
  int damageUnit = 3;
  int damageRolls = 8;  // damage on a hit: unit x 1..rolls
  double splash = 0;    // radius; 0: none
  std::string kind;     // the projectile entity's kind: "rocket", "imp fireball"
  std::string weapon;   // as the hit events name it
};

struct Projectile {
  int entity = -1;
  int owner = -1;  // actor
  glm::dvec3 pos{0, 0, 0};
  glm::dvec3 velocity{0, 0, 0};
  int damageUnit = 3;
  int damageRolls = 8;
  double splash = 0;
  std::string weapon;
  bool alive = true;
};

// What of a blow reaches the victim's health at tick: nothing through an invulnerability
// shield, less the armour's share, which the armour loses.
int absorb(Actor& victim, int damage, int tick);

// The player fires its weapon in hand at the target (its cooldown allowing).
void fire(Game& game, int shooterIndex, int targetIndex);
// A blow of damage from the attacker; a monster hurt turns on its attacker, now and then.
void hurt(Game& game, int victimIndex, int attackerIndex, int damage, const std::string& weapon);
void die(Game& game, int victimIndex, int killerIndex, const std::string& weapon);
// A projectile from the owner toward the target, aimed roughly.
void launch(Game& game, int ownerIndex, int targetIndex, const Missile& missile);
// One tic of every projectile: it flies, hits a body or a wall, or gives out.
void moveProjectiles(Game& game);

}  // namespace gamecomic::sim
