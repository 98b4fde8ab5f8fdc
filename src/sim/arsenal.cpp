#include "sim/arsenal.h"

#include <array>

namespace gamecomic::sim {
namespace {

constexpr std::array kWeapons = {
    Weapon{"fist", Ammo::kNone, 0, 14, 1, 2, 10, 0, 64, true, 0, 0, 0},
    Weapon{"chainsaw", Ammo::kNone, 0, 4, 1, 2, 10, 0, 64, true, 0, 0, 1},
    Weapon{"pistol", Ammo::kBullets, 1, 14, 1, 5, 3, 1.5, 2048, false, 0, 0, 2},
    Weapon{"shotgun", Ammo::kShells, 1, 37, 7, 5, 3, 5.6, 2048, false, 0, 0, 4},
    Weapon{"chaingun", Ammo::kBullets, 1, 4, 1, 5, 3, 2.0, 2048, false, 0, 0, 5},
    Weapon{"super shotgun", Ammo::kShells, 2, 57, 20, 5, 3, 11.2, 2048, false, 0, 0, 6},
    Weapon{"rocket launcher", Ammo::kRockets, 1, 20, 1, 20, 8, 0, 2048, false, 20, 128, 7,
           "rocket"},
    Weapon{"plasma gun", Ammo::kCells, 1, 3, 1, 5, 8, 0, 2048, false, 25, 0, 8, "plasma"},
    Weapon{"bfg9000", Ammo::kCells, 40, 60, 1, 100, 8, 0, 2048, false, 25, 0, 9, "bfg ball"},
};

const Weapon& weapon(std::string_view name) { return *weaponNamed(name); }

const std::array kPickups = {
    Pickup{"shotgun", &weapon("shotgun"), Ammo::kShells, 8},
    Pickup{"super shotgun", &weapon("super shotgun"), Ammo::kShells, 8},
    Pickup{"chaingun", &weapon("chaingun"), Ammo::kBullets, 20},
    Pickup{"rocket launcher", &weapon("rocket launcher"), Ammo::kRockets, 2},
    Pickup{"plasma gun", &weapon("plasma gun"), Ammo::kCells, 40},
    Pickup{"bfg9000", &weapon("bfg9000"), Ammo::kCells, 40},
    Pickup{"chainsaw", &weapon("chainsaw")},
    Pickup{"clip", nullptr, Ammo::kBullets, 10},
    Pickup{"box of bullets", nullptr, Ammo::kBullets, 50},
    Pickup{"shotgun shells", nullptr, Ammo::kShells, 4},
    Pickup{"box of shotgun shells", nullptr, Ammo::kShells, 20},
    Pickup{"rocket", nullptr, Ammo::kRockets, 1},
    Pickup{"box of rockets", nullptr, Ammo::kRockets, 5},
    Pickup{"energy cell", nullptr, Ammo::kCells, 20},
    Pickup{"energy cell pack", nullptr, Ammo::kCells, 100},
    Pickup{"backpack", nullptr, Ammo::kBullets, 10},
    Pickup{"stimpack", nullptr, Ammo::kNone, 0, 10, 100},
    Pickup{"medikit", nullptr, Ammo::kNone, 0, 25, 100},
    Pickup{"health bonus", nullptr, Ammo::kNone, 0, 1, 200},
    Pickup{"soulsphere", nullptr, Ammo::kNone, 0, 100, 200},
    Pickup{"megasphere", nullptr, Ammo::kNone, 0, 200, 200, 200, 0, 0.5},
    Pickup{"berserk", nullptr, Ammo::kNone, 0, 100, 100},
    Pickup{"armor bonus", nullptr, Ammo::kNone, 0, 0, 100, 1, 200, 1.0 / 3},
    Pickup{"green armor", nullptr, Ammo::kNone, 0, 0, 100, 100, 0, 1.0 / 3},
    Pickup{"blue armor", nullptr, Ammo::kNone, 0, 0, 100, 200, 0, 0.5},
    Pickup{"invulnerability", nullptr, Ammo::kNone, 0, 0, 100, 0, 0, 0, 30, true},
    Pickup{"partial invisibility", nullptr, Ammo::kNone, 0, 0, 100, 0, 0, 0, 60, false},
    Pickup{"radiation suit", nullptr, Ammo::kNone, 0, 0, 100, 0, 0, 0, 60, false},
    Pickup{"blue keycard", nullptr, Ammo::kNone, 0, 0, 100, 0, 0, 0, 0, false, true},
    Pickup{"yellow keycard", nullptr, Ammo::kNone, 0, 0, 100, 0, 0, 0, 0, false, true},
    Pickup{"red keycard", nullptr, Ammo::kNone, 0, 0, 100, 0, 0, 0, 0, false, true},
    Pickup{"blue skull key", nullptr, Ammo::kNone, 0, 0, 100, 0, 0, 0, 0, false, true},
    Pickup{"yellow skull key", nullptr, Ammo::kNone, 0, 0, 100, 0, 0, 0, 0, false, true},
    Pickup{"red skull key", nullptr, Ammo::kNone, 0, 0, 100, 0, 0, 0, 0, false, true},
};

constexpr std::array kAttacks = {
    MonsterAttack{"zombieman", 0, 8, 1, 3, 5, 0, 8, 0, "", 60},
    MonsterAttack{"shotgun guy", 0, 8, 3, 3, 5, 0, 8, 0, "", 70},
    MonsterAttack{"heavy weapon dude", 0, 8, 1, 3, 5, 0, 8, 0, "", 12},
    MonsterAttack{"wolfenstein ss", 0, 8, 1, 3, 5, 0, 8, 0, "", 20},
    MonsterAttack{"imp", 3, 8, 0, 3, 5, 3, 8, 10, "imp fireball", 55},
    MonsterAttack{"demon", 4, 10, 0, 3, 5, 0, 8, 0, "", 30, 1200},
    MonsterAttack{"spectre", 4, 10, 0, 3, 5, 0, 8, 0, "", 30, 900},
    MonsterAttack{"lost soul", 3, 8, 0, 3, 5, 0, 8, 0, "", 45},
    MonsterAttack{"cacodemon", 10, 6, 0, 3, 5, 5, 8, 10, "cacodemon ball", 60},
    MonsterAttack{"hell knight", 10, 8, 0, 3, 5, 8, 8, 15, "baron ball", 60},
    MonsterAttack{"baron of hell", 10, 8, 0, 3, 5, 8, 8, 15, "baron ball", 60},
    MonsterAttack{"revenant", 6, 10, 0, 3, 5, 10, 8, 10, "revenant missile", 60},
    MonsterAttack{"mancubus", 0, 8, 0, 3, 5, 8, 8, 20, "mancubus fireball", 80},
    MonsterAttack{"arachnotron", 0, 8, 0, 3, 5, 5, 8, 25, "arachnotron plasma", 10},
    MonsterAttack{"pain elemental", 3, 8, 0, 3, 5, 3, 8, 10, "lost soul", 90},
    MonsterAttack{"arch-vile", 0, 8, 2, 3, 5, 0, 8, 0, "", 90},
    MonsterAttack{"cyberdemon", 0, 8, 0, 3, 5, 20, 8, 20, "rocket", 60, 3000},
    MonsterAttack{"spider mastermind", 0, 8, 3, 3, 5, 0, 8, 0, "", 8, 3000},
};

constexpr MonsterAttack kClaw{"", 3, 8, 0, 3, 5, 0, 8, 0, "", 50};

}  // namespace

const Weapon* weaponNamed(std::string_view name) {
  for (const Weapon& weapon : kWeapons) {
    if (weapon.name == name) return &weapon;
  }
  return nullptr;
}

const Weapon& fist() { return kWeapons[0]; }
const Weapon& pistol() { return kWeapons[2]; }

const Pickup* pickupFor(std::string_view kind) {
  for (const Pickup& pickup : kPickups) {
    if (pickup.kind == kind) return &pickup;
  }
  return nullptr;
}

std::vector<std::string> pickupKinds() {
  std::vector<std::string> kinds;
  for (const Pickup& pickup : kPickups) kinds.emplace_back(pickup.kind);
  return kinds;
}

const MonsterAttack& monsterAttack(std::string_view kind) {
  for (const MonsterAttack& attack : kAttacks) {
    if (attack.kind == kind) return attack;
  }
  return kClaw;
}

}  // namespace gamecomic::sim
