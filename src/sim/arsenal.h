// Doom's weapons, ammunition, pickups and monster attacks, as the simulator plays them. The
// figures follow Doom's own tables (info.c, p_inter.c, p_pspr.c): rates in tics, damage as
// Doom rolls it (a unit times 1..n).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace gamecomic::sim {

enum class Ammo { kNone, kBullets, kShells, kRockets, kCells, kCount };

struct Weapon {
  std::string_view name;  // as logged: "pistol", "shotgun", ...
  Ammo ammo = Ammo::kNone;
  int ammoPerShot = 0;
  int refire = 14;     // tics between shots
  int pellets = 1;     // bullets per shot (hitscan)
  int damageUnit = 5;  // damage = unit * (1..damageRolls)
  int damageRolls = 3;
  double spreadDegrees = 0;  // half-width of the pellet spread
  double range = 2048;       // hitscan range; melee reach for melee weapons
  bool melee = false;
  double projectileSpeed = 0;  // > 0: fires a projectile of this speed (units per tic)
  double splashRadius = 0;
  int rank = 0;                 // bots prefer higher ranks
  std::string_view projectile;  // what a projectile weapon fires: "rocket", "plasma", ...
};

// The weapon of that name, nullptr when there is none.
const Weapon* weaponNamed(std::string_view name);
const Weapon& fist();
const Weapon& pistol();

// What an item does when picked up.
struct Pickup {
  std::string_view kind;  // the thing kind's name
  const Weapon* weapon = nullptr;
  Ammo ammo = Ammo::kNone;
  int ammoAmount = 0;
  int health = 0;
  int healthLimit = 100;  // pickups do not heal past this
  int armor = 0;
  int armorLimit = 0;         // 0: sets armour to `armor` if that is more
  double armorFactor = 0;     // share of damage armour takes: 1/3 green, 1/2 blue
  int shieldSeconds = 0;      // > 0: a power-up that makes its holder "shielded"
  bool invulnerable = false;  // the shield stops all damage
  bool key = false;
};

// The pickup of a thing kind, nullptr for things nobody can pick up.
const Pickup* pickupFor(std::string_view kind);
// The kinds of every pickup, in the table's order ("shotgun", …, "invulnerability", …).
std::vector<std::string> pickupKinds();

// How a monster attacks.
struct MonsterAttack {
  std::string_view kind;
  int meleeUnit = 0;  // melee damage unit (x 1..8 or 1..10), 0: no melee
  int meleeRolls = 8;
  int hitscanPellets = 0;  // > 0: shoots bullets, damage hitscanUnit x 1..hitscanRolls each
  int hitscanUnit = 3;
  int hitscanRolls = 5;
  int projectileUnit = 0;  // > 0: throws projectiles, damage unit x 1..projectileRolls
  int projectileRolls = 8;
  double projectileSpeed = 10;
  std::string_view projectile;  // the projectile's kind: "imp fireball", "rocket", ...
  int refire = 50;              // tics between attacks at best
  double wakeDistance = 1600;
};

// The attack of a monster kind (a plain clawing attack for kinds the table lacks).
const MonsterAttack& monsterAttack(std::string_view kind);

}  // namespace gamecomic::sim
