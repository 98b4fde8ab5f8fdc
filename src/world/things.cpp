// Doom's thing table (after info.c's mobjinfo): kinds, sprites, sizes and monster figures.
#include "world/things.h"

#include <algorithm>
#include <array>
#include <map>

namespace gamecomic::world {

namespace {

using C = ThingClass;
using A = AttackKind;
using K = KeyColor;

constexpr ThingKind player(int n, std::string_view name, C c) {
  return {n, name,     c,       c == C::kPlayerStart ? "PLAY" : "", 'A', 16, 56, false, false, 0,
          0, A::kNone, K::kNone};
}
constexpr ThingKind monster(int n, std::string_view name, std::string_view sprite, int radius,
                            int height, int health, int speed, A attack) {
  return {n,    name,  C::kMonster, sprite, 'A',    radius,  height,
          true, false, health,      speed,  attack, K::kNone};
}
constexpr ThingKind item(int n, std::string_view name, C c, std::string_view sprite,
                         K key = K::kNone) {
  return {n, name, c, sprite, 'A', 20, 16, false, false, 0, 0, A::kNone, key};
}
constexpr ThingKind decor(int n, std::string_view name, std::string_view sprite, char frame,
                          int radius, int height, bool solid, bool hanging = false) {
  return {n, name, C::kDecoration, sprite,  frame, radius, height, solid, hanging,
          0, 0,    A::kNone,       K::kNone};
}

// Sorted by doomednum (checked in thingKinds()).
constexpr auto kThings = std::to_array<ThingKind>({
    player(1, "player1 start", C::kPlayerStart),
    player(2, "player2 start", C::kPlayerStart),
    player(3, "player3 start", C::kPlayerStart),
    player(4, "player4 start", C::kPlayerStart),
    item(5, "blue keycard", C::kKey, "BKEY", K::kBlue),
    item(6, "yellow keycard", C::kKey, "YKEY", K::kYellow),
    monster(7, "spider mastermind", "SPID", 128, 100, 3000, 12, A::kHitscan),
    item(8, "backpack", C::kAmmo, "BPAK"),
    monster(9, "shotgun guy", "SPOS", 20, 56, 30, 8, A::kHitscan),
    decor(10, "bloody mess", "PLAY", 'W', 16, 16, false),
    player(11, "deathmatch start", C::kDeathmatchStart),
    decor(12, "bloody mess 2", "PLAY", 'W', 16, 16, false),
    item(13, "red keycard", C::kKey, "RKEY", K::kRed),
    {14, "teleport destination", C::kTeleportDestination, "", 'A', 20, 16, false, false, 0, 0,
     A::kNone, K::kNone},
    decor(15, "dead player", "PLAY", 'N', 16, 16, false),
    monster(16, "cyberdemon", "CYBR", 40, 110, 4000, 16, A::kProjectile),
    item(17, "energy cell pack", C::kAmmo, "CELP"),
    decor(18, "dead zombieman", "POSS", 'L', 20, 16, false),
    decor(19, "dead shotgun guy", "SPOS", 'L', 20, 16, false),
    decor(20, "dead imp", "TROO", 'M', 20, 16, false),
    decor(21, "dead demon", "SARG", 'N', 30, 16, false),
    decor(22, "dead cacodemon", "HEAD", 'L', 31, 16, false),
    decor(23, "dead lost soul", "SKUL", 'K', 16, 16, false),
    decor(24, "pool of blood and flesh", "POL5", 'A', 20, 16, false),
    decor(25, "impaled human", "POL1", 'A', 16, 16, true),
    decor(26, "twitching impaled human", "POL6", 'A', 16, 16, true),
    decor(27, "skull on a pole", "POL4", 'A', 16, 16, true),
    decor(28, "five skulls shish kebab", "POL2", 'A', 16, 16, true),
    decor(29, "pile of skulls and candles", "POL3", 'A', 16, 16, true),
    decor(30, "tall green pillar", "COL1", 'A', 16, 16, true),
    decor(31, "short green pillar", "COL2", 'A', 16, 16, true),
    decor(32, "tall red pillar", "COL3", 'A', 16, 16, true),
    decor(33, "short red pillar", "COL4", 'A', 16, 16, true),
    decor(34, "candle", "CAND", 'A', 20, 16, false),
    decor(35, "candelabra", "CBRA", 'A', 16, 16, true),
    decor(36, "short green pillar with heart", "COL5", 'A', 16, 16, true),
    decor(37, "short red pillar with skull", "COL6", 'A', 16, 16, true),
    item(38, "red skull key", C::kKey, "RSKU", K::kRed),
    item(39, "yellow skull key", C::kKey, "YSKU", K::kYellow),
    item(40, "blue skull key", C::kKey, "BSKU", K::kBlue),
    decor(41, "evil eye", "CEYE", 'A', 16, 16, true),
    decor(42, "floating skull rock", "FSKU", 'A', 16, 16, true),
    decor(43, "burnt tree", "TRE1", 'A', 16, 16, true),
    decor(44, "tall blue firestick", "TBLU", 'A', 16, 16, true),
    decor(45, "tall green firestick", "TGRN", 'A', 16, 16, true),
    decor(46, "tall red firestick", "TRED", 'A', 16, 16, true),
    decor(47, "brown stump", "SMIT", 'A', 16, 16, true),
    decor(48, "tall techno column", "ELEC", 'A', 16, 16, true),
    decor(49, "hanging victim, twitching", "GOR1", 'A', 16, 68, true, true),
    decor(50, "hanging victim, arms out", "GOR2", 'A', 16, 84, true, true),
    decor(51, "hanging victim, one-legged", "GOR3", 'A', 16, 84, true, true),
    decor(52, "hanging pair of legs", "GOR4", 'A', 16, 68, true, true),
    decor(53, "hanging leg", "GOR5", 'A', 16, 52, true, true),
    decor(54, "large brown tree", "TRE2", 'A', 32, 16, true),
    decor(55, "short blue firestick", "SMBT", 'A', 16, 16, true),
    decor(56, "short green firestick", "SMGT", 'A', 16, 16, true),
    decor(57, "short red firestick", "SMRT", 'A', 16, 16, true),
    monster(58, "spectre", "SARG", 30, 56, 150, 10, A::kMelee),
    decor(59, "hanging victim, arms out (passable)", "GOR2", 'A', 20, 84, false, true),
    decor(60, "hanging pair of legs (passable)", "GOR4", 'A', 20, 68, false, true),
    decor(61, "hanging victim, one-legged (passable)", "GOR3", 'A', 20, 52, false, true),
    decor(62, "hanging leg (passable)", "GOR5", 'A', 20, 52, false, true),
    decor(63, "hanging victim, twitching (passable)", "GOR1", 'A', 20, 68, false, true),
    monster(64, "arch-vile", "VILE", 20, 56, 700, 15, A::kHitscan),
    monster(65, "heavy weapon dude", "CPOS", 20, 56, 70, 8, A::kHitscan),
    monster(66, "revenant", "SKEL", 20, 56, 300, 10, A::kMeleeAndProjectile),
    monster(67, "mancubus", "FATT", 48, 64, 600, 8, A::kProjectile),
    monster(68, "arachnotron", "BSPI", 64, 64, 500, 12, A::kProjectile),
    monster(69, "hell knight", "BOS2", 24, 64, 500, 8, A::kMeleeAndProjectile),
    decor(70, "burning barrel", "FCAN", 'A', 16, 16, true),
    monster(71, "pain elemental", "PAIN", 31, 56, 400, 8, A::kProjectile),
    monster(72, "commander keen", "KEEN", 16, 72, 100, 0, A::kNone),
    decor(73, "hanging victim, guts removed", "HDB1", 'A', 16, 88, true, true),
    decor(74, "hanging victim, guts and brain removed", "HDB2", 'A', 16, 88, true, true),
    decor(75, "hanging torso, looking down", "HDB3", 'A', 16, 64, true, true),
    decor(76, "hanging torso, open skull", "HDB4", 'A', 16, 64, true, true),
    decor(77, "hanging torso, looking up", "HDB5", 'A', 16, 64, true, true),
    decor(78, "hanging torso, brain removed", "HDB6", 'A', 16, 64, true, true),
    decor(79, "pool of blood", "POB1", 'A', 20, 16, false),
    decor(80, "pool of blood 2", "POB2", 'A', 20, 16, false),
    decor(81, "pool of brains", "BRS1", 'A', 20, 16, false),
    item(82, "super shotgun", C::kWeapon, "SGN2"),
    item(83, "megasphere", C::kHealth, "MEGA"),
    monster(84, "wolfenstein ss", "SSWV", 20, 56, 50, 8, A::kHitscan),
    decor(85, "tall techno floor lamp", "TLMP", 'A', 16, 16, true),
    decor(86, "short techno floor lamp", "TLP2", 'A', 16, 16, true),
    {87, "monster spawn spot", C::kDecoration, "", 'A', 20, 32, false, false, 0, 0, A::kNone,
     K::kNone},
    {88, "boss brain", C::kMonster, "BBRN", 'A', 16, 16, true, false, 250, 0, A::kNone, K::kNone},
    {89, "monster spawner", C::kDecoration, "", 'A', 20, 32, false, false, 0, 0, A::kNone,
     K::kNone},
    item(2001, "shotgun", C::kWeapon, "SHOT"),
    item(2002, "chaingun", C::kWeapon, "MGUN"),
    item(2003, "rocket launcher", C::kWeapon, "LAUN"),
    item(2004, "plasma gun", C::kWeapon, "PLAS"),
    item(2005, "chainsaw", C::kWeapon, "CSAW"),
    item(2006, "bfg9000", C::kWeapon, "BFUG"),
    item(2007, "clip", C::kAmmo, "CLIP"),
    item(2008, "shotgun shells", C::kAmmo, "SHEL"),
    item(2010, "rocket", C::kAmmo, "ROCK"),
    item(2011, "stimpack", C::kHealth, "STIM"),
    item(2012, "medikit", C::kHealth, "MEDI"),
    item(2013, "soulsphere", C::kHealth, "SOUL"),
    item(2014, "health bonus", C::kHealth, "BON1"),
    item(2015, "armor bonus", C::kArmor, "BON2"),
    item(2018, "green armor", C::kArmor, "ARM1"),
    item(2019, "blue armor", C::kArmor, "ARM2"),
    item(2022, "invulnerability", C::kPowerup, "PINV"),
    item(2023, "berserk", C::kPowerup, "PSTR"),
    item(2024, "partial invisibility", C::kPowerup, "PINS"),
    item(2025, "radiation suit", C::kPowerup, "SUIT"),
    item(2026, "computer area map", C::kPowerup, "PMAP"),
    decor(2028, "floor lamp", "COLU", 'A', 16, 16, true),
    {2035, "barrel", C::kDecoration, "BAR1", 'A', 10, 42, true, false, 20, 0, A::kNone, K::kNone},
    item(2045, "light amplification visor", C::kPowerup, "PVIS"),
    item(2046, "box of rockets", C::kAmmo, "BROK"),
    item(2047, "energy cell", C::kAmmo, "CELL"),
    item(2048, "box of bullets", C::kAmmo, "AMMO"),
    item(2049, "box of shotgun shells", C::kAmmo, "SBOX"),
    monster(3001, "imp", "TROO", 20, 56, 60, 8, A::kMeleeAndProjectile),
    monster(3002, "demon", "SARG", 30, 56, 150, 10, A::kMelee),
    monster(3003, "baron of hell", "BOSS", 24, 64, 1000, 8, A::kMeleeAndProjectile),
    monster(3004, "zombieman", "POSS", 20, 56, 20, 8, A::kHitscan),
    monster(3005, "cacodemon", "HEAD", 31, 56, 400, 8, A::kMeleeAndProjectile),
    monster(3006, "lost soul", "SKUL", 16, 56, 100, 8, A::kCharge),
});

}  // namespace

std::span<const ThingKind> thingKinds() { return kThings; }

const ThingKind* thingKind(int doomednum) {
  const auto found =
      std::lower_bound(kThings.begin(), kThings.end(), doomednum,
                       [](const ThingKind& kind, int n) { return kind.doomednum < n; });
  return found != kThings.end() && found->doomednum == doomednum ? &*found : nullptr;
}

const ThingKind* thingKindNamed(std::string_view name) {
  static const std::map<std::string_view, const ThingKind*> byName = [] {
    std::map<std::string_view, const ThingKind*> table;
    for (const ThingKind& kind : kThings) table.emplace(kind.name, &kind);
    return table;
  }();
  const auto found = byName.find(name);
  return found == byName.end() ? nullptr : found->second;
}

}  // namespace gamecomic::world
