// The bodies in play, players (bots) and monsters: what both have is the Actor itself; a
// player's own state and a monster's are apart in it, and only its role's one is used.
#pragma once

#include <array>
#include <glm/vec3.hpp>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "sim/arsenal.h"
#include "sim/scenario.h"
#include "world/world.h"

namespace gamecomic::sim {

enum class Role { kPlayer, kMonster };

// A player's weapons, ammunition and keys.
struct Inventory {
  const Weapon* weapon = &pistol();  // in hand
  std::set<std::string_view> weapons{"fist", "pistol"};
  std::array<int, static_cast<size_t>(Ammo::kCount)> ammo{};
  std::set<std::string> keys;

  int& ammoOf(Ammo kind) { return ammo[static_cast<size_t>(kind)]; }
  int ammoOf(Ammo kind) const { return ammo[static_cast<size_t>(kind)]; }
  // Held, and loaded enough for a shot.
  bool canUse(const Weapon& candidate) const {
    return weapons.count(candidate.name) &&
           (candidate.ammo == Ammo::kNone || ammoOf(candidate.ammo) >= candidate.ammoPerShot);
  }
};

// Where a bot is going and how it is getting on.
struct Route {
  std::vector<int> path;  // nav nodes
  size_t step = 0;        // the next node of the path
  int goalItem = -1;      // the item's entity
  int goalZone = -1;
  int replanAt = 0;
  double closest = 1e18;  // nearest it came to the next node of its path
  int closerSince = 0;    // when it last came nearer
  double lastGoalDistance = 1e18;
  std::set<int> visitedZones;
  std::set<int> unreachableItems;  // entities
  std::set<int> unreachableZones;
  std::set<int> badNodes;  // nav nodes it got stuck trying to reach
};

struct PlayerState {
  const PlayerSpec* spec = nullptr;
  Inventory inventory;
  Route route;
  glm::dvec3 start{0, 0, 0};
  double startAngle = 0;
  int respawnAt = -1;
  // Fighting.
  int lastFiredTick = -1000;
  int fighting = -1;  // the enemy being fought
  int fightSince = 0;
  int lastHitTick = 0;             // when it last hurt that enemy
  std::map<int, int> ignoreUntil;  // enemies given up on, until a tick
  int heard = -1;                  // deathmatch: the player whose shots it last heard
  int heardTick = -1000;
  // Talking.
  int talkAfter = 0;
  std::set<std::string> warnedOf;  // monster kinds already warned about
  std::set<int> met;               // players met
  int lastMeetTick = -100000;
};

struct MonsterState {
  std::string kindName;  // "imp"
  const world::ThingKind* kind = nullptr;
  const MonsterAttack* attack = nullptr;
  int target = -1;  // actor index
  bool awake = false;
  bool ambush = false;  // deaf: wakes only on sight
  // Chase direction, Doom style.
  double moveDir = 0;
  int moveCount = 0;
};

struct Actor {
  Role role = Role::kPlayer;
  int entity = -1;   // index into the session's entities
  std::string name;  // for lines
  world::Body body;
  glm::dvec3 pos{0, 0, 0};
  double angle = 0;
  int health = 100;
  int armor = 0;
  double armorFactor = 0;  // share of damage the armour takes
  bool alive = true;
  int cooldown = 0;  // tics until it may attack again
  int shieldUntil = 0;
  bool invulnerable = false;
  int zone = -1;
  int zoneCandidate = -1;  // a zone it is entering
  int zoneCandidateTics = 0;
  std::set<int> seeing;  // actors in sight
  PlayerState player;    // role kPlayer only
  MonsterState monster;  // role kMonster only
};

}  // namespace gamecomic::sim
