// Mapping the engine's trace to a session log (see mapper.h, docs/formats/import.md).
#include "importer/mapper.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "log/player_colors.h"
#include "sim/angles.h"
#include "sim/arsenal.h"
#include "sim/movement.h"
#include "sim/perception.h"
#include "world/things.h"

namespace gamecomic::importer {
namespace {

constexpr double kFracUnit = 65536;
constexpr int kZoneSettleTics = 4;       // tics in a new zone before it counts, as simulate does
constexpr int kShotReachTics = 35;       // a player's shot is aimed at whom it hits this soon
constexpr size_t kActivationsKept = 32;  // lines used or crossed lately, to find who opened a door
constexpr int kActivationTics = 35 * 3;
constexpr double kFieldOfView = 120;  // degrees a player looks ahead, as simulate has it
constexpr double kTeleportJump = 64;  // units in one tic: further than anything walks or flies

// Doom's weapons (weapontype_t), by the number the trace gives.
const char* const kWeapons[] = {"fist",     "pistol",          "shotgun",
                                "chaingun", "rocket launcher", "plasma gun",
                                "bfg9000",  "chainsaw",        "super shotgun"};

// Projectiles by their sprite (docs/log-format.md's list); other missiles are left out.
std::string projectileKind(const std::string& sprite) {
  static const std::map<std::string, std::string> kinds = {{"BAL1", "imp fireball"},
                                                           {"BAL2", "cacodemon ball"},
                                                           {"BAL7", "baron ball"},
                                                           {"FATB", "revenant missile"},
                                                           {"MANF", "mancubus fireball"},
                                                           {"APLS", "arachnotron plasma"},
                                                           {"MISL", "rocket"},
                                                           {"PLSS", "plasma"},
                                                           {"BFS1", "bfg ball"}};
  const auto found = kinds.find(sprite);
  return found == kinds.end() ? std::string() : found->second;
}

std::string weaponName(int64_t weapon) {
  return weapon >= 0 && weapon < static_cast<int64_t>(std::size(kWeapons)) ? kWeapons[weapon]
                                                                           : std::string();
}

// Powers (powertype_t bits) that shield a player as the log means it: invulnerability,
// partial invisibility, the radiation suit.
constexpr int64_t kShieldingPowers = (1 << 0) | (1 << 2) | (1 << 3);

std::string capitalized(std::string_view word) {
  std::string text(word);
  if (!text.empty() && text[0] >= 'a' && text[0] <= 'z') text[0] = static_cast<char>(text[0] - 32);
  return text;
}

}  // namespace

TraceMapper::TraceMapper(const Demo& demo, const world::World& world, ImportResult& result)
    : demo_(demo),
      world_(world),
      result_(result),
      session_(result.session),
      logger_(session_),
      sight_(world.spatial) {
  const auto& things = world.map.things;
  for (size_t i = 0; i < things.size(); ++i) {
    mapThings_[{things[i].type, static_cast<int>(std::lround(things[i].x)),
                static_cast<int>(std::lround(things[i].y))}]
        .push_back(static_cast<int>(i));
  }
  nextSerial_ = static_cast<int>(things.size());
}

bool TraceMapper::take(TraceRecord record) {
  switch (record.kind) {
    case 'H':
      if (record.number(0) != kTraceVersion)
        throw std::runtime_error(fmt::format("the engine writes trace version {}, not {}",
                                             record.number(0), kTraceVersion));
      return true;
    case 'L':
      if (levelSeen_) {
        // The level began again: a single-player death, or the next map. The session is one
        // map played once.
        applyTic();
        result_.ending = "restart";
        result_.tics = tic_;
        complete_ = true;
        return false;
      }
      levelSeen_ = true;
      return true;
    case 'T':
      if (tic_ >= 0) applyTic();
      tic_ = static_cast<int>(record.number(0));
      if (tic_ > 0) {
        logger_.beginTick(tic_);
        eventsThisTic_ = 0;
      }
      return true;
    case 'E':
      applyTic();
      result_.ending = record.word(0);
      result_.tics = static_cast<int>(record.number(1));
      countsLeft_ = demo_.players();
      complete_ = countsLeft_ == 0;
      return !complete_;
    case 'C': {
      EngineCounts counts;
      counts.slot = static_cast<int>(record.number(0));
      counts.kills = static_cast<int>(record.number(1));
      counts.items = static_cast<int>(record.number(2));
      counts.secrets = static_cast<int>(record.number(3));
      for (size_t i = 0; i < kMaxPlayers; ++i)
        counts.frags[i] = static_cast<int>(record.number(4 + i));
      result_.engine.push_back(counts);
      complete_ = --countsLeft_ <= 0;
      return !complete_;
    }
    default:
      if (tic_ < 0)
        throw std::runtime_error(
            fmt::format("the engine's trace, line {}: a record before the first tic", record.line));
      pending_.push_back(std::move(record));
      return true;
  }
}

void TraceMapper::applyTic() {
  if (tic_ < 0) return;
  std::fill(touched_.begin(), touched_.end(), false);
  weaponOnTarget_.clear();
  for (const TraceRecord& record : pending_) {
    if (record.kind == 'N') registerThing(record);
  }
  for (const TraceRecord& record : pending_) {
    if (record.kind == 'M') moveThing(record);
  }
  // The players' bodies are known now: the players' records say which is whose.
  for (const TraceRecord& record : pending_) {
    if (record.kind == 'P') updatePlayer(record);
  }
  // Things seen for the first time enter the log (at tic 0 as its first state).
  for (auto& [id, thing] : things_) {
    (void)id;
    if (thing.seen && thing.entity < 0 && thing.role != Role::kNone &&
        thing.role != Role::kPlayerBody)
      addEntity(thing);
  }
  for (size_t i = 0; i < pending_.size(); ++i) applyEvent(pending_[i], i);
  for (const TraceRecord& record : pending_) {
    if (record.kind == 'S') moveSector(record);
  }
  trackZones();
  if (tic_ > 0 && tic_ % sim::kSightInterval == 0) trackSight();
  if (tic_ > 0) {
    for (size_t e = 0; e < states_.size(); ++e) {
      if (touched_[e]) logger_.update(static_cast<int>(e), states_[e]);
    }
  }
  pending_.clear();
}

void TraceMapper::registerThing(const TraceRecord& record) {
  Thing thing;
  const int type = static_cast<int>(record.number(1));
  thing.doomednum = static_cast<int>(record.number(2));
  const std::string& sprite = record.word(3);
  const int64_t flags = record.number(4);
  thing.countKill = (flags & mobjflag::kCountKill) != 0;
  if (type == 0) {
    thing.role = Role::kPlayerBody;  // MT_PLAYER: a player's, or a voodoo doll
  } else if (flags & mobjflag::kMissile) {
    thing.kind = projectileKind(sprite);
    if (!thing.kind.empty()) thing.role = Role::kProjectile;
  } else if (const world::ThingKind* kind = world::thingKind(thing.doomednum)) {
    thing.kind = std::string(kind->name);
    switch (kind->thingClass) {
      case world::ThingClass::kMonster:
        thing.role = Role::kMonster;
        break;
      case world::ThingClass::kWeapon:
      case world::ThingClass::kAmmo:
      case world::ThingClass::kHealth:
      case world::ThingClass::kArmor:
      case world::ThingClass::kPowerup:
      case world::ThingClass::kKey:
        thing.role = Role::kItem;
        break;
      default:
        break;
    }
  }
  things_[record.number(0)] = std::move(thing);
}

void TraceMapper::moveThing(const TraceRecord& record) {
  const auto found = things_.find(record.number(0));
  if (found == things_.end()) return;
  Thing& thing = found->second;
  EntityState& state = thing.state;
  state.x = static_cast<double>(record.number(1)) / kFracUnit;
  state.y = static_cast<double>(record.number(2)) / kFracUnit;
  state.z = static_cast<double>(record.number(3)) / kFracUnit;
  state.angle = static_cast<double>(record.number(4)) * 360.0 / 4294967296.0;
  state.health = static_cast<int>(record.number(6));
  thing.seen = true;
  const int entity = thing.entity;
  if (entity < 0) return;
  EntityState& logged = states_[static_cast<size_t>(entity)];
  if (std::hypot(state.x - logged.x, state.y - logged.y) > kTeleportJump)
    zoneTracks_[static_cast<size_t>(entity)].teleported = tic_;
  logged.x = state.x;
  logged.y = state.y;
  logged.z = state.z;
  logged.angle = state.angle;
  if (thing.role == Role::kMonster) logged.health = state.health;
  touched_[static_cast<size_t>(entity)] = true;
}

void TraceMapper::updatePlayer(const TraceRecord& record) {
  const auto slot = static_cast<size_t>(record.number(0));
  if (slot >= kMaxPlayers) return;
  Player& player = players_[slot];
  const int64_t body = record.number(1);
  const auto found = things_.find(body);
  if (found == things_.end()) return;
  Thing& thing = found->second;
  const bool reborn = player.entity >= 0 && player.thing != body;
  EntityState now = player.entity < 0 ? thing.state : states_[static_cast<size_t>(player.entity)];
  if (reborn) {
    // A new body at a start; the old one stays behind as a corpse the log leaves out.
    if (const auto old = things_.find(player.thing); old != things_.end()) {
      old->second.player = -1;
      old->second.entity = -1;
    }
    now.x = thing.state.x;
    now.y = thing.state.y;
    now.z = thing.state.z;
    now.angle = thing.state.angle;
  }
  now.health = static_cast<int>(record.number(2));
  now.armor = static_cast<int>(record.number(3));
  player.weapon = static_cast<int>(record.number(4));
  now.weapon = weaponName(player.weapon);
  now.shielded = (record.number(5) & kShieldingPowers) != 0;
  player.thing = body;
  thing.player = static_cast<int>(slot);
  if (player.entity < 0) {
    const PlayerColorInfo& color = playerColorInfo(static_cast<PlayerColor>(slot));
    Entity entity;
    entity.id = std::string(color.name);
    entity.entityClass = "player";
    entity.name = capitalized(color.name);
    entity.color = std::string(color.name);
    now.zone = world_.zones.zoneAt(world_.spatial, {now.x, now.y});
    entity.initial = now;
    player.entity = tic_ == 0 ? logger_.addEntity(entity) : logger_.spawn(tic_, entity);
    states_.push_back(now);
    touched_.push_back(false);
    zoneTracks_.emplace_back();
  } else {
    EntityState& logged = states_[static_cast<size_t>(player.entity)];
    if (reborn) emit("spawn", player.entity);
    if (now.shielded != logged.shielded) emit("shield", player.entity).on = now.shielded;
    logged = now;
    touched_[static_cast<size_t>(player.entity)] = true;
  }
  thing.entity = player.entity;
}

int TraceMapper::addEntity(Thing& thing) {
  Entity entity;
  int index = -1;
  if (thing.role != Role::kProjectile && tic_ == 0) {
    const auto found =
        mapThings_.find({thing.doomednum, static_cast<int>(std::lround(thing.state.x)),
                         static_cast<int>(std::lround(thing.state.y))});
    if (found != mapThings_.end() && !found->second.empty()) {
      index = found->second.front();
      found->second.pop_front();
    }
  }
  if (index < 0 && thing.role != Role::kProjectile) index = nextSerial_++;
  switch (thing.role) {
    case Role::kMonster:
      entity.id = fmt::format("m{}", index);
      entity.entityClass = "monster";
      break;
    case Role::kItem:
      entity.id = fmt::format("i{}", index);
      entity.entityClass = "item";
      break;
    default:
      entity.id = fmt::format("p{}", nextProjectile_++);
      entity.entityClass = "projectile";
      break;
  }
  entity.kind = thing.kind;
  entity.initial = thing.state;
  if (thing.role != Role::kMonster) entity.initial.health = 0;
  entity.initial.zone = world_.zones.zoneAt(world_.spatial, {thing.state.x, thing.state.y});
  thing.entity = tic_ == 0 ? logger_.addEntity(entity) : logger_.spawn(tic_, entity);
  states_.push_back(entity.initial);
  touched_.push_back(false);
  zoneTracks_.emplace_back();
  if (thing.countKill) countedKills_.push_back(thing.entity);
  return thing.entity;
}

int TraceMapper::entityOf(int64_t id) const {
  if (id == 0) return -1;
  const auto found = things_.find(id);
  return found == things_.end() ? -1 : found->second.entity;
}

Event& TraceMapper::emit(const std::string& kind, int a, int b) {
  ++eventsThisTic_;
  return logger_.event(kind, a, b);
}

std::string TraceMapper::weaponOf(int64_t inflictor, int64_t source) const {
  if (const auto found = things_.find(inflictor);
      found != things_.end() && found->second.role == Role::kProjectile)
    return found->second.kind;
  const auto shooter = things_.find(source);
  if (shooter == things_.end()) return "";
  if (shooter->second.player >= 0)
    return weaponName(players_[static_cast<size_t>(shooter->second.player)].weapon);
  if (shooter->second.role == Role::kMonster && inflictor == source) {
    const sim::MonsterAttack& attack = sim::monsterAttack(shooter->second.kind);
    return attack.hitscanPellets > 0 ? "bullets" : "claws";
  }
  return "";
}

std::string TraceMapper::nameOf(int entity) const {
  const Entity& known = session_.entities[static_cast<size_t>(entity)];
  return known.entityClass == "player" ? known.name : known.kind;
}

void TraceMapper::beat(int entity, const std::string& kind, int with, const std::string& detail) {
  const Entity& known = session_.entities[static_cast<size_t>(entity)];
  if (known.entityClass != "player") return;
  result_.truth.push_back({tic_, known.id, kind,
                           with >= 0 ? session_.entities[static_cast<size_t>(with)].id : "",
                           detail});
}

void TraceMapper::applyEvent(const TraceRecord& record, size_t index) {
  switch (record.kind) {
    case 'A': {  // a monster begins an attack
      const int monster = entityOf(record.number(0));
      if (monster < 0 || session_.entities[static_cast<size_t>(monster)].entityClass != "monster")
        return;
      Event& shot = emit("shoot", monster, entityOf(record.number(1)));
      const sim::MonsterAttack& attack =
          sim::monsterAttack(session_.entities[static_cast<size_t>(monster)].kind);
      shot.weapon = record.number(3)            ? "claws"
                    : attack.projectileUnit > 0 ? std::string(attack.projectile)
                                                : std::string("bullets");
      return;
    }
    case 'F': {  // a player fires
      const auto found = things_.find(record.number(0));
      if (found == things_.end() || found->second.player < 0) return;
      const auto slot = static_cast<size_t>(found->second.player);
      int target = -1;
      for (size_t j = index + 1; j < pending_.size() && target < 0; ++j) {
        if (pending_[j].kind == 'D' && pending_[j].number(2) == record.number(0))
          target = entityOf(pending_[j].number(0));
      }
      Event& shot = emit("shoot", players_[slot].entity, target);
      shot.weapon = weaponName(record.number(3));
      pendingShots_[slot] = target < 0 ? PendingShot{tic_, eventsThisTic_ - 1} : PendingShot{};
      return;
    }
    case 'D': {  // damage taken
      const int victim = entityOf(record.number(0));
      const int attacker = entityOf(record.number(2));
      const std::string weapon = weaponOf(record.number(1), record.number(2));
      weaponOnTarget_[record.number(0)] = weapon;
      if (victim < 0 || attacker < 0) return;
      Event& hit = emit("hit", attacker, victim);
      hit.damage = static_cast<double>(record.number(3));
      hit.weapon = weapon;
      // The shot a player fired lately, still aimed at nobody, was aimed at this one.
      const auto shooter = things_.find(record.number(2));
      if (shooter == things_.end() || shooter->second.player < 0 || victim == attacker) return;
      PendingShot& shot = pendingShots_[static_cast<size_t>(shooter->second.player)];
      if (shot.tic <= 0 || shot.tic >= tic_ || tic_ - shot.tic > kShotReachTics) return;
      const auto tick = std::lower_bound(session_.ticks.begin(), session_.ticks.end(), shot.tic,
                                         [](const Tick& t, int at) { return t.t < at; });
      if (tick != session_.ticks.end() && tick->t == shot.tic && shot.event < tick->events.size())
        tick->events[shot.event].b = victim;
      shot = PendingShot{};
      return;
    }
    case 'K': {  // a kill
      const int victim = entityOf(record.number(1));
      if (victim < 0) return;
      const int killer = entityOf(record.number(0));
      if (killer >= 0) {
        Event& kill = emit("kill", killer, victim);
        if (const auto weapon = weaponOnTarget_.find(record.number(1));
            weapon != weaponOnTarget_.end())
          kill.weapon = weapon->second;
      }
      emit("die", victim, killer);
      unsee(victim);
      if (killer >= 0) {
        beat(victim, "death", killer, nameOf(killer));
        if (killer != victim) beat(killer, "kill", victim, nameOf(victim));
      } else {
        beat(victim, "death", victim, "the level");
      }
      return;
    }
    case 'G': {  // a pickup
      const int who = entityOf(record.number(0));
      const int item = entityOf(record.number(1));
      if (who < 0 || item < 0) return;
      emit("pickup", who, item);
      const Entity& picked = session_.entities[static_cast<size_t>(item)];
      const world::ThingKind* kind = world::thingKindNamed(picked.kind);
      if (kind && kind->thingClass == world::ThingClass::kPowerup)
        beat(who, "powerup", item, picked.kind);
      return;
    }
    case 'R': {  // a thing leaves the world
      const auto found = things_.find(record.number(0));
      if (found == things_.end()) return;
      if (found->second.entity >= 0 && found->second.player < 0) {
        states_[static_cast<size_t>(found->second.entity)].present = false;
        touched_[static_cast<size_t>(found->second.entity)] = true;
      }
      if (found->second.player < 0) things_.erase(found);
      return;
    }
    case 'U': {  // a line used or crossed
      activations_.push_back(
          {tic_, entityOf(record.number(0)), static_cast<int>(record.number(3))});
      if (activations_.size() > kActivationsKept) activations_.pop_front();
      return;
    }
    default:
      return;
  }
}

void TraceMapper::moveSector(const TraceRecord& record) {
  const auto sector = static_cast<size_t>(record.number(0));
  if (sector >= world_.motions.size() || sector >= world_.map.sectors.size() ||
      sector >= sight_.sectorCount())
    return;
  const double floor = static_cast<double>(record.number(1)) / kFracUnit;
  const double ceiling = static_cast<double>(record.number(2)) / kFracUnit;
  sight_.setHeights(static_cast<int>(sector), {floor, ceiling});
  const world::SectorMotion& motion = world_.motions[sector];
  if (!motion.door && !motion.lift) return;
  const world::Sector& rest = world_.map.sectors[sector];
  const bool away = motion.door ? ceiling != rest.ceilingHeight : floor != rest.floorHeight;
  const auto open = openMovers_.find(static_cast<int>(sector));
  const char* kind = motion.door ? "door" : "lift";
  if (away && open == openMovers_.end()) {
    // Who set it moving: the last to use or cross a line that acts on it.
    int by = -1;
    for (auto it = activations_.rbegin(); it != activations_.rend() && by < 0; ++it) {
      if (it->entity < 0 || tic_ - it->tic > kActivationTics) continue;
      if (it->line < 0 || static_cast<size_t>(it->line) >= world_.map.linedefs.size()) continue;
      const world::Linedef& line = world_.map.linedefs[static_cast<size_t>(it->line)];
      if ((line.tag != 0 && line.tag == rest.tag) ||
          world_.map.backSector(line) == static_cast<int>(sector))
        by = it->entity;
    }
    if (by < 0) return;  // moving by itself (a lift that runs for ever): nobody's door
    Event& event = emit(kind, by);
    event.on = true;
    event.extra["sector"] = std::to_string(sector);
    openMovers_[static_cast<int>(sector)] = by;
  } else if (!away && open != openMovers_.end()) {
    Event& event = emit(kind, open->second);
    event.on = false;
    event.extra["sector"] = std::to_string(sector);
    openMovers_.erase(open);
  }
}

void TraceMapper::trackZones() {
  for (size_t e = 0; e < states_.size(); ++e) {
    const Entity& entity = session_.entities[e];
    if (entity.entityClass != "player" && entity.entityClass != "monster") continue;
    EntityState& state = states_[e];
    ZoneTrack& track = zoneTracks_[e];
    if (!touched_[e] && track.candidate < 0) continue;
    if (state.health <= 0 || !state.present) continue;
    const int zone = world_.zones.zoneAt(world_.spatial, {state.x, state.y});
    if (tic_ == 0 || state.zone < 0) {
      if (state.zone != zone) touched_[e] = true;
      state.zone = zone;
      continue;
    }
    if (zone == world::kNoIndex || zone == state.zone) {
      track.candidate = -1;
      continue;
    }
    if (zone != track.candidate) {
      track.candidate = zone;
      track.tics = 0;
    }
    if (++track.tics < kZoneSettleTics) continue;
    Event& enter = emit("enter", static_cast<int>(e));
    enter.zone = zone;
    enter.from = state.zone;
    // The trace knows a teleport from a walk: a walk between zones no passage joins (it
    // crossed a small zone in between within the settling tics) went through an opening.
    const bool jumped = track.teleported >= 0 && tic_ - track.teleported <= kZoneSettleTics;
    const std::string passage = sim::passageKind(world_, state.zone, zone);
    enter.via = jumped ? "teleport" : passage == "teleport" ? "opening" : passage;
    state.zone = zone;
    track.candidate = -1;
    touched_[e] = true;
  }
}

void TraceMapper::trackSight() {
  const auto alive = [this](size_t e) {
    const EntityState& state = states_[e];
    return state.present && state.health > 0;
  };
  const auto heightOf = [this](size_t e) {
    const world::ThingKind* kind = world::thingKindNamed(session_.entities[e].kind);
    return kind ? static_cast<double>(kind->height) : world::kPlayerHeight;
  };
  for (const Player& player : players_) {
    if (player.entity < 0) continue;
    const auto viewer = static_cast<size_t>(player.entity);
    std::set<int> now;
    if (alive(viewer)) {
      const EntityState& from = states_[viewer];
      const glm::dvec3 eye(from.x, from.y, from.z + world::kPlayerEyeHeight);
      for (size_t e = 0; e < states_.size(); ++e) {
        const std::string& entityClass = session_.entities[e].entityClass;
        if (e == viewer || (entityClass != "monster" && entityClass != "player") || !alive(e))
          continue;
        const EntityState& to = states_[e];
        const double distance = std::hypot(to.x - from.x, to.y - from.y);
        if (distance > sim::kSightRange) continue;
        const double heading = sim::headingTo({from.x, from.y}, {to.x, to.y});
        if (distance > 64 && std::abs(sim::angleDelta(from.angle, heading)) > kFieldOfView / 2)
          continue;
        if (sight_.lineOfSight(eye, {to.x, to.y, to.z + heightOf(e) / 2}))
          now.insert(static_cast<int>(e));
      }
    }
    std::set<int>& seen = seeing_[player.entity];
    for (int e : now) {
      if (!seen.count(e)) emit("see", player.entity, e).on = true;
    }
    for (int e : seen) {
      if (!now.count(e)) emit("see", player.entity, e).on = false;
    }
    seen = std::move(now);
  }
}

void TraceMapper::unsee(int entity) {
  // The dead see nothing, and are not seen as the living are (a body is no one in view).
  if (const auto found = seeing_.find(entity); found != seeing_.end()) {
    for (int e : found->second) emit("see", entity, e).on = false;
    found->second.clear();
  }
  for (auto& [viewer, seen] : seeing_) {
    if (seen.erase(entity)) emit("see", viewer, entity).on = false;
  }
}

void TraceMapper::finish() { logger_.finish(); }

}  // namespace gamecomic::importer
