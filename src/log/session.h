// The session log in memory: what happened in one recorded session of the game.
//
// A Session is the typed form of a session log file (docs/log-format.md): the world it was
// played in, its zones, its entities with their state at tick 0, and the ticks at which
// something changed. Every element keeps the place in the file it came from, so a later stage
// can point a user at the line of the log that it cannot use.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace gamecomic {

inline constexpr int kLogFormatVersion = 1;

struct WorldRef {
  std::string engine = "doom";
  std::string wad;      // file name of the WAD, as given to the logger
  std::string wadSha1;  // optional; empty when unknown
  std::string map;      // "MAP01", "E1M1"
  FileLoc loc;
};

struct Zone {
  std::string id;
  std::string name;  // short and readable, for captions: "the courtyard"
  bool outdoor = false;
  FileLoc loc;
};

// The changing part of an entity. Absent fields in a <set> leave the value as it was.
struct EntityState {
  bool present = true;    // false before it spawns and after it is gone (an item picked up)
  double x = 0, y = 0, z = 0;  // Doom map units; z is the height of the feet
  double angle = 0;       // degrees, counter-clockwise from east, in [0, 360)
  int health = 0;
  int armor = 0;
  std::string weapon;
  int zone = -1;          // index into Session::zones, -1 when unknown
  bool shielded = false;

  bool operator==(const EntityState&) const = default;
};

// What never changes about an entity, plus its state when it appears.
struct Entity {
  std::string id;
  std::string entityClass;  // player, monster, item, projectile, or another word
  std::string kind;         // imp, shotgun, medikit …; empty for players
  std::string name;         // display name; defaults to the id
  std::string color;        // players: green, indigo, brown, red
  int spawnTick = 0;        // the tick it appears; 0 for the initial entities
  EntityState initial;
  FileLoc loc;
};

// One attribute of a <set>. Which member is meaningful depends on the attribute.
enum class Attribute { kPresent, kX, kY, kZ, kAngle, kHealth, kArmor, kWeapon, kZone, kShielded };

struct AttributeChange {
  Attribute attribute;
  double number = 0;   // numbers, flags (0/1) and zone indices
  std::string text;    // weapon
};

struct Change {
  int entity = -1;  // index into Session::entities
  std::vector<AttributeChange> attributes;
  FileLoc loc;
};

// An event: a durative interaction (on set) or an action (its outset only, on unset).
struct Event {
  std::string kind;  // see, shoot, hit, kill, die, pickup, say, enter, shield, … (open)
  int a = -1;        // the entity doing it (index), always set
  int b = -1;        // the entity it is done to, -1 when none
  std::optional<bool> on;  // durative: true at the start, false at the end
  int zone = -1;     // enter: the zone entered
  int from = -1;     // enter: the zone left, -1 when unknown
  std::string via;   // enter: door, stairs, lift, outdoor, opening
  std::string weapon;
  std::optional<double> damage;
  std::string text;  // say
  // Attributes this format does not name, kept verbatim so new kinds can carry data.
  std::map<std::string, std::string> extra;
  FileLoc loc;
};

struct Tick {
  int t = 0;
  std::vector<int> spawned;  // entities that appear at this tick (their <entity> element)
  std::vector<Change> changes;
  std::vector<Event> events;
  FileLoc loc;
};

struct Session {
  std::string source;  // the file it was read from, for messages
  int tickrate = 35;   // ticks per second
  WorldRef world;
  std::vector<Zone> zones;
  std::vector<Entity> entities;
  std::vector<Tick> ticks;  // strictly increasing t, all > 0

  // The last tick of the session (0 when nothing happened after the start).
  int lastTick() const { return ticks.empty() ? 0 : ticks.back().t; }
  double seconds() const { return static_cast<double>(lastTick()) / tickrate; }
  // Index of the entity or zone with this id, -1 if none.
  int findEntity(std::string_view id) const;
  int findZone(std::string_view id) const;
};

}  // namespace gamecomic
