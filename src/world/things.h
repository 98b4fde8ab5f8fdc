// What the things of a map are: a table from Doom's thing type numbers (doomednum) to a kind
// with its class, sprite, size and, for monsters, what the simulator needs to play them.
//
// The figures follow Doom's own tables (info.c). Thing types the table lacks are unknown
// things: thingKind returns nullptr and the caller decides (the world ignores them). Which
// skills and modes a placed thing appears in: thingAppears() and the kThing* flags in map.h.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace gamecomic::world {

enum class ThingClass : uint8_t {
  kPlayerStart,      // types 1..4
  kDeathmatchStart,  // type 11
  kTeleportDestination,
  kMonster,
  kWeapon,
  kAmmo,
  kHealth,
  kArmor,
  kPowerup,
  kKey,
  kDecoration,  // may block movement: see ThingKind::solid
};

enum class AttackKind : uint8_t {
  kNone,
  kMelee,               // bites and claws at close range only
  kHitscan,             // bullets: instant, along a line of sight
  kProjectile,          // a missile that flies (fireballs, rockets, plasma)
  kMeleeAndProjectile,  // claws when close, throws when far
  kCharge,              // flies at the target (lost soul)
};

enum class KeyColor : uint8_t { kNone, kBlue, kYellow, kRed };

struct ThingKind {
  int doomednum = 0;
  std::string_view name;  // "imp", "shotgun", "medikit", "player1 start"
  ThingClass thingClass = ThingClass::kDecoration;
  std::string_view sprite;  // 4-letter prefix ("TROO"); empty for markers with no picture
  char frame = 'A';         // the frame to show while standing (dead bodies use later ones)
  int radius = 20;          // map units
  int height = 16;
  bool solid = false;    // blocks movement
  bool hanging = false;  // hangs from the ceiling
  // Monsters (0 / kNone otherwise).
  int health = 0;
  int speed = 0;  // map units per step (Doom steps a monster every few tics)
  AttackKind attack = AttackKind::kNone;
  KeyColor key = KeyColor::kNone;  // keys (and the colour of skull keys)
};

// The thing types that code asks for by number (the table below has them all, with names).
namespace doomednum {
inline constexpr int kPlayer1Start = 1;
inline constexpr int kPlayer4Start = 4;
inline constexpr int kDeathmatchStart = 11;
inline constexpr int kMegasphere = 83;
inline constexpr int kSoulsphere = 2013;
inline constexpr int kArmorBonus = 2015;
}  // namespace doomednum

// The kind of a doomednum, or nullptr when the table does not know it.
const ThingKind* thingKind(int doomednum);
// The kind with this name ("imp", "dead zombieman", "invulnerability"), or nullptr.
const ThingKind* thingKindNamed(std::string_view name);
// The whole table, sorted by doomednum.
std::span<const ThingKind> thingKinds();

}  // namespace gamecomic::world
