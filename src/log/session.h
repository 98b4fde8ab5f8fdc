// The session log in memory: what happened in one recorded session of the game.
//
// A Session is the typed form of a session log file (docs/log-format.md): the world it was
// played in, its zones, its entities with their state at tick 0, and the ticks at which
// something changed. Every element keeps the place in the file it came from, so a later stage
// can point a user at the line of the log that it cannot use.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace gamecomic {

inline constexpr int kLogFormatVersion = 1;
// Positions in a log lie within this many map units of the origin (Doom's maps: 32768).
inline constexpr double kLogCoordinateLimit = 1'048'576;

// The line of the log file an element came from (Session::source names the file); 0 for
// elements made in memory.
struct LogLine {
  int line = 0;
};

struct WorldRef {
  std::string engine = "doom";
  std::string wad;      // file name of the WAD, as given to the logger
  std::string wadSha1;  // optional; empty when unknown
  std::string map;      // "MAP01", "E1M1"
  LogLine loc;
};

struct Zone {
  std::string id;
  std::string name;  // short and readable, for captions: "the courtyard"
  bool outdoor = false;
  LogLine loc;
};

// The changing part of an entity. Absent fields in a <set> leave the value as it was.
struct EntityState {
  bool present = true;         // false before it spawns and after it is gone (an item picked up)
  double x = 0, y = 0, z = 0;  // Doom map units; z is the height of the feet
  double angle = 0;            // degrees, counter-clockwise from east, in [0, 360)
  int health = 0;
  int armor = 0;
  std::string weapon;
  int zone = -1;  // index into Session::zones, -1 when unknown
  bool shielded = false;

  bool operator==(const EntityState&) const = default;
};

// What never changes about an entity, plus its state when it appears.
struct Entity {
  std::string id;
  std::string entityClass;  // player, monster, item, projectile, or another word
  std::string kind;         // imp, shotgun, medikit …; empty for players
  std::string name;         // display name; defaults to the id
  std::string color;        // players: a name of playerColors() (log/player_colors.h), or empty
  int spawnTick = 0;        // the tick it appears; 0 for the initial entities
  EntityState initial;
  LogLine loc;
};

// The attributes a <set> can change.
enum class Attribute : uint16_t {
  kPresent = 1 << 0,
  kX = 1 << 1,
  kY = 1 << 2,
  kZ = 1 << 3,
  kAngle = 1 << 4,
  kHealth = 1 << 5,
  kArmor = 1 << 6,
  kWeapon = 1 << 7,
  kZone = 1 << 8,
  kShielded = 1 << 9,
};

// One <set>: new values for some attributes of one entity. Only the attributes whose bit is in
// `changed` mean anything; the others keep their value.
struct Change {
  int entity = -1;  // index into Session::entities
  uint16_t changed = 0;
  EntityState values;
  LogLine loc;

  bool has(Attribute attribute) const { return (changed & static_cast<uint16_t>(attribute)) != 0; }
  // Sets one attribute's bit; the value goes into `values`.
  void mark(Attribute attribute) { changed |= static_cast<uint16_t>(attribute); }
  // Applies the changed attributes to a state.
  void applyTo(EntityState& state) const;
};

// An event: a durative interaction (on set) or an action (its outset only, on unset).
struct Event {
  std::string kind;        // see, shoot, hit, kill, die, pickup, say, enter, shield, … (open)
  int a = -1;              // the entity doing it (index), always set
  int b = -1;              // the entity it is done to, -1 when none
  std::optional<bool> on;  // durative: true at the start, false at the end
  int zone = -1;           // enter: the zone entered
  int from = -1;           // enter: the zone left, -1 when unknown
  std::string via;         // enter: door, stairs, lift, outdoor, opening
  std::string weapon;
  std::optional<double> damage;
  std::string text;  // say
  // Attributes this format does not name, kept verbatim so new kinds can carry data.
  std::map<std::string, std::string> extra;
  LogLine loc;
};

struct Tick {
  int t = 0;
  std::vector<int> spawned;  // entities that appear at this tick (their <entity> element)
  std::vector<Change> changes;
  std::vector<Event> events;
  LogLine loc;
};

struct Session {
  std::string source;  // the file it was read from, for messages
  int tickrate = 35;   // ticks per second
  std::string date;    // when it was played, "YYYY-MM-DD[Thh:mm:ss]"; empty when unknown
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
  std::vector<std::string> playerIds() const;  // the ids of the players, in the log's order
  // The place of an element, for messages of later stages.
  FileLoc locate(LogLine where) const { return FileLoc{source, where.line}; }
};

}  // namespace gamecomic
