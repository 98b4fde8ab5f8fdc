// The simulation loop: bots pick goals and fight, monsters wake and chase, doors and lifts
// move, projectiles fly; the Logger turns each tic's state into the changes of a session log.
#include "sim/simulator.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <map>
#include <set>

#include "core/atomic_file.h"
#include "core/random.h"
#include "core/text.h"
#include "sim/arsenal.h"
#include "sim/dialogue.h"

namespace gamecomic::sim {
namespace {

using glm::dvec2;
using glm::dvec3;

constexpr double kPi = 3.14159265358979323846;
constexpr int kSightInterval = 5;  // tics between sight checks
constexpr double kSightRange = 2048;
constexpr double kPickupReach = 32;
constexpr int kRespawnTics = 105;
constexpr int kDoorOpenTics = 150;
constexpr int kLiftWaitTics = 105;
constexpr double kDoorSpeed = 4;  // units a tic
constexpr int kReplyDelay = 55;
constexpr int kTalkCooldown = 6 * kTicsPerSecond;
constexpr double kMeetDistance = 320;
constexpr double kHearingRange = 1400;  // deathmatch: how far a player hears gunfire

double degrees(double radians) { return radians * 180.0 / kPi; }
double radians(double degrees) { return degrees * kPi / 180.0; }
// The signed difference b - a in degrees, in (-180, 180].
double angleDelta(double a, double b) {
  double d = std::fmod(b - a, 360.0);
  if (d <= -180) d += 360;
  if (d > 180) d -= 360;
  return d;
}
double normalized(double angle) {
  angle = std::fmod(angle, 360.0);
  return angle < 0 ? angle + 360 : angle;
}
double headingTo(dvec2 from, dvec2 to) {
  return normalized(degrees(std::atan2(to.y - from.y, to.x - from.x)));
}
dvec2 flat(dvec3 v) { return {v.x, v.y}; }

enum class Role { kPlayer, kMonster };

struct Actor {
  Role role = Role::kPlayer;
  int entity = -1;       // index into the session's entities
  std::string name;      // for lines
  std::string kindName;  // monsters: "imp"
  const PlayerSpec* spec = nullptr;
  const world::ThingKind* kind = nullptr;
  const MonsterAttack* attack = nullptr;
  world::Body body;
  dvec3 pos{0, 0, 0};
  double angle = 0;
  int health = 100;
  int armor = 0;
  double armorFactor = 0;
  bool alive = true;
  const Weapon* weapon = &pistol();
  std::set<std::string_view> weapons{"fist", "pistol"};
  std::array<int, static_cast<size_t>(Ammo::kCount)> ammo{};
  std::set<std::string> keys;
  int cooldown = 0;
  int target = -1;  // actor index
  bool awake = false;
  bool ambush = false;
  // Navigation.
  std::vector<int> path;
  size_t step = 0;
  int goalItem = -1;
  int goalZone = -1;
  int replanAt = 0;
  double closest = 1e18;  // nearest it came to the next node of its path
  int closerSince = 0;    // when it last came nearer
  double lastGoalDistance = 1e18;
  std::set<int> visited;
  std::set<int> unreachable;
  std::set<int> badNodes;  // nav nodes it got stuck trying to reach
  // Monster chase direction, Doom style.
  double moveDir = 0;
  int moveCount = 0;
  // State.
  int shieldUntil = 0;
  bool invulnerable = false;
  int respawnAt = -1;
  int talkAfter = 0;
  int zone = -1;
  int zoneCandidate = -1;
  int zoneCandidateTics = 0;
  dvec3 start{0, 0, 0};
  double startAngle = 0;
  std::set<int> seeing;            // actors in sight
  std::set<std::string> warnedOf;  // monster kinds already warned about
  std::set<int> met;               // players met
  int lastMeetTick = -100000;
  int lastFiredTick = -1000;
  int fighting = -1;  // the enemy being fought
  int fightSince = 0;
  int lastHitTick = 0;             // when it last hurt that enemy
  std::map<int, int> ignoreUntil;  // enemies given up on, until a tick
  int heard = -1;                  // deathmatch: the player whose shots it last heard
  int heardTick = -1000;
};

struct Item {
  int entity = -1;
  const world::ThingKind* kind = nullptr;
  const Pickup* pickup = nullptr;
  dvec3 pos{0, 0, 0};
  bool present = true;
  int respawnAt = -1;
};

struct Projectile {
  int entity = -1;
  int owner = -1;  // actor
  dvec3 pos{0, 0, 0};
  dvec3 velocity{0, 0, 0};
  int damageUnit = 3;
  double splash = 0;
  std::string weapon;
  bool alive = true;
};

struct Mover {  // a door (ceiling) or a lift (floor)
  int sector = -1;
  bool door = true;
  double rest = 0;  // closed ceiling / raised floor
  double away = 0;  // open ceiling / lowered floor
  double current = 0;
  int phase = 0;  // 0 at rest, 1 moving away, 2 away, 3 returning
  int awayUntil = 0;
  int by = -1;  // actor that set it going
  dvec2 boundsMin{0, 0}, boundsMax{0, 0};
};

struct PendingLine {
  int tick = 0;
  int speaker = -1;
  int to = -1;
  std::string text;
  Situation situation = Situation::kGreeting;
  std::string kind;
  bool reply = false;
};

// Records the world into a Session: the state at tic 0, then per tic only what changed
// beyond a small epsilon, and the events.
class Logger {
 public:
  explicit Logger(Session& session) : session_(session) {}

  int addEntity(Entity entity) {
    if (entity.name.empty()) entity.name = entity.id;
    session_.entities.push_back(std::move(entity));
    logged_.push_back(session_.entities.back().initial);
    return static_cast<int>(session_.entities.size()) - 1;
  }
  int spawn(int tick, Entity entity) {
    entity.spawnTick = tick;
    const int index = addEntity(std::move(entity));
    current().spawned.push_back(index);
    return index;
  }
  void beginTick(int t) {
    if (!pending_.changes.empty() || !pending_.events.empty() || !pending_.spawned.empty()) flush();
    pending_ = Tick{};
    pending_.t = t;
  }
  Event& event(std::string kind, int a, int b = -1) {
    Event& event = current().events.emplace_back();
    event.kind = std::move(kind);
    event.a = a;
    event.b = b;
    return event;
  }
  // Compares the entity's state with what the log last said and writes the difference.
  void update(int entity, EntityState state) {
    state.x = std::round(state.x * 10) / 10;
    state.y = std::round(state.y * 10) / 10;
    state.z = std::round(state.z * 10) / 10;
    state.angle = normalized(std::round(state.angle));
    if (state.angle >= 360) state.angle = 0;
    EntityState& last = logged_[entity];
    Change change;
    change.entity = entity;
    if (state.present != last.present) change.mark(Attribute::kPresent);
    const bool moved = std::abs(state.x - last.x) >= 0.5 || std::abs(state.y - last.y) >= 0.5;
    if (moved && state.x != last.x) change.mark(Attribute::kX);
    if (moved && state.y != last.y) change.mark(Attribute::kY);
    if (std::abs(state.z - last.z) >= 0.5) change.mark(Attribute::kZ);
    if (std::abs(angleDelta(last.angle, state.angle)) >= 2) change.mark(Attribute::kAngle);
    if (state.health != last.health) change.mark(Attribute::kHealth);
    if (state.armor != last.armor) change.mark(Attribute::kArmor);
    if (state.weapon != last.weapon) change.mark(Attribute::kWeapon);
    if (state.zone != last.zone) change.mark(Attribute::kZone);
    if (state.shielded != last.shielded) change.mark(Attribute::kShielded);
    if (!change.changed) return;
    change.values = state;
    change.applyTo(last);
    current().changes.push_back(std::move(change));
  }
  void finish() { flush(); }

 private:
  Tick& current() { return pending_; }
  void flush() {
    if (pending_.changes.empty() && pending_.events.empty() && pending_.spawned.empty()) return;
    session_.ticks.push_back(std::move(pending_));
    pending_ = Tick{};
  }

  Session& session_;
  std::vector<EntityState> logged_;
  Tick pending_;
};

class Simulation {
 public:
  Simulation(const Scenario& scenario, const world::World& world, const std::string& wadLabel)
      : scenario_(scenario),
        world_(world),
        spatial_(world.spatial),
        rng_(scenario.seed),
        logger_(result_.session) {
    Session& session = result_.session;
    session.source = "simulated";
    session.tickrate = kTicsPerSecond;
    session.world = {"doom", wadLabel, "", world.map.name, {}};
    for (const world::Zone& zone : world.zones.zones)
      session.zones.push_back({zone.id, zone.name, zone.outdoor, {}});
    placePlayers();
    placeThings();
    setUpMovers();
    for (const ScriptedLine& line : scenario.lines) {
      if (line.atSeconds) {
        schedule({static_cast<int>(std::lround(*line.atSeconds * kTicsPerSecond)),
                  actorOf(line.speaker), actorOf(line.to), line.text, Situation::kGreeting, "",
                  true});
      }
    }
  }

  SimulationResult run(const std::function<void(int, int)>& progress) {
    const int total = static_cast<int>(std::lround(scenario_.seconds * kTicsPerSecond));
    for (tick_ = 1; tick_ <= total; ++tick_) {
      logger_.beginTick(tick_);
      step();
      if (progress && tick_ % 175 == 0) progress(tick_, total);
    }
    logger_.finish();
    if (progress) progress(total, total);
    return std::move(result_);
  }

 private:
  // ---- Setting up -------------------------------------------------------------------------

  double floorAt(dvec2 p) const { return spatial_.floorAt(p).value_or(0); }
  int zoneAt(dvec2 p) const { return world_.zones.zoneAt(spatial_, p); }

  std::vector<const world::Thing*> startsOfType(int lo, int hi) const {
    std::vector<const world::Thing*> starts;
    for (const world::Thing& thing : world_.map.things) {
      if (thing.type >= lo && thing.type <= hi) starts.push_back(&thing);
    }
    std::stable_sort(starts.begin(), starts.end(),
                     [](auto* a, auto* b) { return a->type < b->type; });
    return starts;
  }

  // A spot `ring` body widths from a start, inside the map, on about the start's floor.
  dvec2 besideStart(const world::Thing& start, int ring) const {
    const dvec2 at(start.x, start.y);
    for (int k = 0; k < 8; ++k) {
      const double heading = radians(90.0 + 45.0 * k);
      const dvec2 spot = at + dvec2(std::cos(heading), std::sin(heading)) * (40.0 * ring);
      if (spatial_.sectorAt(spot) == world::kNoIndex ||
          !spatial_.lineOfSight(dvec3(at, floorAt(at) + 32), dvec3(spot, floorAt(spot) + 32))) {
        continue;
      }
      if (std::abs(floorAt(spot) - floorAt(at)) <= world::kMaxStep) return spot;
    }
    return at;  // nowhere beside it: on the start itself, as Doom's coop players may be
  }

  void placePlayers() {
    auto starts = startsOfType(1, 4);
    deathmatchStarts_ = startsOfType(11, 11);
    // A deathmatch start in a pit that a switch raises (MAP21's) leads nowhere for our bots,
    // which use no switches: such starts are left out while others lead somewhere.
    std::vector<const world::Thing*> open;
    const int enough = std::min(200, static_cast<int>(world_.nav.nodes.size() / 4));
    for (const world::Thing* start : deathmatchStarts_) {
      const dvec2 at(start->x, start->y);
      const int node = world_.nav.nearestNode(spatial_, dvec3(at, floorAt(at)));
      if (node != world::kNoIndex && world_.nav.reachableCount(node, enough) >= enough)
        open.push_back(start);
    }
    if (!open.empty()) deathmatchStarts_ = std::move(open);
    if (scenario_.mode == Mode::kDeathmatch && !deathmatchStarts_.empty())
      starts = deathmatchStarts_;
    for (size_t i = 0; i < scenario_.players.size(); ++i) {
      const PlayerSpec& spec = scenario_.players[i];
      Actor actor;
      actor.role = Role::kPlayer;
      actor.spec = &spec;
      actor.name = spec.name;
      if (!starts.empty()) {
        const world::Thing& start = *starts[i % starts.size()];
        actor.start = dvec3(start.x, start.y, 0);
        // Players beyond the map's starts stand beside one, where there is floor to stand on.
        if (i >= starts.size())
          actor.start = dvec3(besideStart(start, static_cast<int>(i / starts.size())), 0);
        actor.startAngle = normalized(start.angle);
      }
      actor.start.z = floorAt(flat(actor.start));
      actor.pos = actor.start;
      actor.angle = actor.startAngle;
      actor.ammo[static_cast<size_t>(Ammo::kBullets)] = 50;
      actor.zone = zoneAt(flat(actor.pos));
      actor.visited.insert(actor.zone);
      actor.talkAfter = kTicsPerSecond;
      Entity entity;
      entity.id = spec.id;
      entity.entityClass = "player";
      entity.name = spec.name;
      entity.color = spec.color;
      entity.initial = stateOf(actor);
      actor.entity = logger_.addEntity(entity);
      actors_.push_back(std::move(actor));
    }
  }

  void placeThings() {
    for (size_t i = 0; i < world_.map.things.size(); ++i) {
      const world::Thing& thing = world_.map.things[i];
      const world::ThingKind* kind = world::thingKind(thing.type);
      if (!kind || !world::thingAppears(thing.flags, scenario_.skill, true)) continue;
      const dvec2 at(thing.x, thing.y);
      if (spatial_.sectorAt(at) == world::kNoIndex) continue;
      if (kind->thingClass == world::ThingClass::kMonster) {
        if (!scenario_.monsters) continue;
        Actor actor;
        actor.role = Role::kMonster;
        actor.kind = kind;
        actor.kindName = std::string(kind->name);
        actor.name = actor.kindName;
        actor.attack = &monsterAttack(kind->name);
        actor.body = {static_cast<double>(kind->radius), static_cast<double>(kind->height),
                      world::kMaxStep, true};
        actor.pos = dvec3(at, floorAt(at));
        actor.angle = normalized(thing.angle);
        actor.health = kind->health;
        actor.ambush = (thing.flags & world::kThingAmbush) != 0;
        actor.zone = zoneAt(at);
        actor.moveDir = actor.angle;
        Entity entity;
        entity.id = fmt::format("m{}", i);
        entity.entityClass = "monster";
        entity.kind = actor.kindName;
        entity.initial = stateOf(actor);
        actor.entity = logger_.addEntity(entity);
        actors_.push_back(std::move(actor));
      } else if (const Pickup* pickup = pickupFor(kind->name)) {
        addItem(*kind, *pickup, at, normalized(thing.angle), fmt::format("i{}", i));
      }
    }
    // The scenario's own items, after the map's.
    for (size_t i = 0; i < scenario_.items.size(); ++i) {
      const PlacedItem& placed = scenario_.items[i];
      const dvec2 at(placed.x, placed.y);
      if (spatial_.sectorAt(at) == world::kNoIndex) {
        throw InputError(placed.loc,
                         fmt::format("the {} at ({}, {}) is not inside any sector of {}",
                                     placed.kind, placed.x, placed.y, scenario_.map));
      }
      const world::ThingKind* kind = world::thingKindNamed(placed.kind);
      if (!kind)
        throw InputError(placed.loc, "the map format has no thing called '" + placed.kind + "'");
      addItem(*kind, *pickupFor(placed.kind), at, 0, fmt::format("s{}", i + 1));
    }
  }

  void addItem(const world::ThingKind& kind, const Pickup& pickup, dvec2 at, double angle,
               std::string id) {
    Item item;
    item.kind = &kind;
    item.pickup = &pickup;
    item.pos = dvec3(at, floorAt(at));
    Entity entity;
    entity.id = std::move(id);
    entity.entityClass = "item";
    entity.kind = std::string(kind.name);
    entity.initial.x = item.pos.x;
    entity.initial.y = item.pos.y;
    entity.initial.z = item.pos.z;
    entity.initial.angle = angle;
    entity.initial.zone = zoneAt(at);
    item.entity = logger_.addEntity(entity);
    items_.push_back(item);
  }

  void setUpMovers() {
    std::vector<dvec2> lo(world_.map.sectors.size(), dvec2(1e18)),
        hi(world_.map.sectors.size(), dvec2(-1e18));
    for (const world::Linedef& line : world_.map.linedefs) {
      for (int sector : {world_.map.frontSector(line), world_.map.backSector(line)}) {
        if (sector == world::kNoIndex) continue;
        for (int v : {line.v1, line.v2}) {
          const dvec2 p(world_.map.vertexes[v].x, world_.map.vertexes[v].y);
          lo[sector] = glm::min(lo[sector], p);
          hi[sector] = glm::max(hi[sector], p);
        }
      }
    }
    moverOfSector_.assign(world_.map.sectors.size(), -1);
    for (size_t s = 0; s < world_.motions.size(); ++s) {
      const world::SectorMotion& motion = world_.motions[s];
      if (!motion.door && !motion.lift) continue;
      const world::SectorHeights heights = spatial_.heights(static_cast<int>(s));
      Mover mover;
      mover.sector = static_cast<int>(s);
      mover.door = motion.door;
      mover.rest = motion.door ? heights.ceiling : heights.floor;
      mover.away = motion.door ? std::max(motion.openCeiling, heights.floor + 1)
                               : std::min(motion.lowFloor, heights.floor);
      if (mover.away == mover.rest) continue;
      mover.current = mover.rest;
      mover.boundsMin = lo[s];
      mover.boundsMax = hi[s];
      moverOfSector_[s] = static_cast<int>(movers_.size());
      movers_.push_back(mover);
    }
  }

  int actorOf(const std::string& id) const {
    for (size_t i = 0; i < actors_.size(); ++i) {
      if (actors_[i].role == Role::kPlayer && actors_[i].spec->id == id) return static_cast<int>(i);
    }
    return -1;
  }

  EntityState stateOf(const Actor& actor) const {
    EntityState state;
    state.present = true;
    state.x = actor.pos.x;
    state.y = actor.pos.y;
    state.z = actor.pos.z;
    state.angle = actor.angle;
    state.health = actor.health;
    state.armor = actor.armor;
    state.weapon = actor.role == Role::kPlayer ? std::string(actor.weapon->name) : std::string();
    state.zone = actor.zone;
    state.shielded = actor.shieldUntil > tick_;
    return state;
  }

  // ---- One tic ------------------------------------------------------------------------------

  void step() {
    moveMovers();
    if (tick_ % kSightInterval == 0) updateSight();
    for (size_t i = 0; i < actors_.size(); ++i) {
      Actor& actor = actors_[i];
      if (actor.cooldown > 0) --actor.cooldown;
      if (!actor.alive) {
        if (actor.role == Role::kPlayer && actor.respawnAt == tick_) respawn(static_cast<int>(i));
        continue;
      }
      if (actor.role == Role::kPlayer) {
        thinkPlayer(static_cast<int>(i));
      } else if (actor.awake) {
        thinkMonster(static_cast<int>(i));
      }
    }
    moveProjectiles();
    respawnItems();
    updateShields();
    sayLines();
    for (Actor& actor : actors_) {
      trackZone(actor);
      logger_.update(actor.entity, stateOf(actor));
    }
  }

  // ---- Doors and lifts --------------------------------------------------------------------

  void startMover(int sector, int by) {
    if (sector < 0 || sector >= static_cast<int>(moverOfSector_.size())) return;
    const int index = moverOfSector_[sector];
    if (index < 0) return;
    Mover& mover = movers_[index];
    if (mover.phase == 1 || mover.phase == 2) {
      mover.awayUntil =
          std::max(mover.awayUntil, tick_ + (mover.door ? kDoorOpenTics : kLiftWaitTics));
      return;
    }
    mover.phase = 1;
    mover.by = by;
    Event& event = logger_.event(mover.door ? "door" : "lift", actors_[by].entity);
    event.on = true;
    event.extra["sector"] = std::to_string(sector);
  }

  bool bodyInside(const Mover& mover) const {
    for (const Actor& actor : actors_) {
      if (!actor.alive) continue;
      const double r = actor.body.radius;
      if (actor.pos.x + r >= mover.boundsMin.x && actor.pos.x - r <= mover.boundsMax.x &&
          actor.pos.y + r >= mover.boundsMin.y && actor.pos.y - r <= mover.boundsMax.y) {
        return true;
      }
    }
    return false;
  }

  void moveMovers() {
    for (Mover& mover : movers_) {
      if (mover.phase == 0) continue;
      const double direction = mover.away > mover.rest ? 1 : -1;
      if (mover.phase == 1) {
        mover.current += direction * kDoorSpeed;
        if ((mover.current - mover.away) * direction >= 0) {
          mover.current = mover.away;
          mover.phase = 2;
          mover.awayUntil = tick_ + (mover.door ? kDoorOpenTics : kLiftWaitTics);
        }
      } else if (mover.phase == 2) {
        if (tick_ >= mover.awayUntil && (mover.door ? !bodyInside(mover) : true)) mover.phase = 3;
      } else if (mover.phase == 3) {
        if (mover.door && bodyInside(mover)) {
          mover.phase = 1;  // something is in the way: open again, as Doom does
          continue;
        }
        mover.current -= direction * kDoorSpeed;
        if ((mover.current - mover.rest) * direction <= 0) {
          mover.current = mover.rest;
          mover.phase = 0;
          Event& event = logger_.event(mover.door ? "door" : "lift", actors_[mover.by].entity);
          event.on = false;
          event.extra["sector"] = std::to_string(mover.sector);
        }
      }
      world::SectorHeights heights = spatial_.heights(mover.sector);
      (mover.door ? heights.ceiling : heights.floor) = mover.current;
      spatial_.setHeights(mover.sector, heights);
    }
    // Bodies stand on the highest floor under them: a lift carries them, a drop lets them fall.
    for (Actor& actor : actors_) {
      if (actor.alive) actor.pos.z = spatial_.spanUnder(flat(actor.pos), actor.body.radius).floor;
    }
  }

  // ---- Sight --------------------------------------------------------------------------------

  dvec3 eye(const Actor& actor) const {
    return actor.pos +
           dvec3(0, 0,
                 actor.role == Role::kPlayer ? world::kPlayerEyeHeight : actor.body.height * 0.7);
  }
  dvec3 centre(const Actor& actor) const {
    return actor.pos + dvec3(0, 0, actor.body.height * 0.5);
  }

  bool canSee(const Actor& from, const Actor& to, double fieldOfView) const {
    const double distance = glm::distance(flat(from.pos), flat(to.pos));
    if (distance > kSightRange) return false;
    if (fieldOfView < 360 && distance > 64 &&
        std::abs(angleDelta(from.angle, headingTo(flat(from.pos), flat(to.pos)))) >
            fieldOfView / 2) {
      return false;
    }
    return spatial_.lineOfSight(eye(from), centre(to));
  }

  // Monsters that are awake know where their target is; players look ahead, and hear another
  // player close by, or one whose shots they just heard.
  double fieldOfView(const Actor& actor, const Actor& other) const {
    if (actor.role == Role::kMonster) return 360;
    if (other.role == Role::kPlayer && scenario_.mode == Mode::kDeathmatch) {
      const bool heard = actor.heard >= 0 && &actors_[actor.heard] == &other &&
                         tick_ - actor.heardTick < kTicsPerSecond;
      if (heard || glm::distance(flat(actor.pos), flat(other.pos)) < 256) return 360;
    }
    return 120;
  }

  bool enemies(const Actor& a, const Actor& b) const {
    if (a.role != b.role) return true;
    return a.role == Role::kPlayer && scenario_.mode == Mode::kDeathmatch;
  }

  void updateSight() {
    for (size_t i = 0; i < actors_.size(); ++i) {
      Actor& actor = actors_[i];
      std::set<int> now;
      if (actor.alive && (actor.role == Role::kPlayer || actor.awake)) {
        for (size_t j = 0; j < actors_.size(); ++j) {
          const Actor& other = actors_[j];
          if (i == j || !other.alive) continue;
          if (actor.role == Role::kMonster && static_cast<int>(j) != actor.target) continue;
          if (actor.role == Role::kPlayer && other.role == Role::kMonster && !other.awake &&
              glm::distance(flat(actor.pos), flat(other.pos)) > 1200) {
            continue;
          }
          if (canSee(actor, other, fieldOfView(actor, other))) now.insert(static_cast<int>(j));
        }
      }
      for (int j : now) {
        if (!actor.seeing.count(j)) {
          logger_.event("see", actor.entity, actors_[j].entity).on = true;
          if (actor.role == Role::kPlayer) noticed(static_cast<int>(i), j);
        }
      }
      for (int j : actor.seeing) {
        if (!now.count(j)) logger_.event("see", actor.entity, actors_[j].entity).on = false;
      }
      actor.seeing = std::move(now);
    }
    // Idle monsters look for players (ambushers only by sight, in front of them).
    for (size_t i = 0; i < actors_.size(); ++i) {
      Actor& monster = actors_[i];
      if (monster.role != Role::kMonster || !monster.alive || monster.awake) continue;
      if ((tick_ / kSightInterval + static_cast<int>(i)) % 2) continue;
      for (size_t j = 0; j < actors_.size(); ++j) {
        const Actor& player = actors_[j];
        if (player.role != Role::kPlayer || !player.alive) continue;
        if (glm::distance(flat(monster.pos), flat(player.pos)) > monster.attack->wakeDistance)
          continue;
        if (canSee(monster, player, monster.ambush ? 180 : 360)) {
          wake(static_cast<int>(i), static_cast<int>(j));
          break;
        }
      }
    }
  }

  void wake(int monsterIndex, int targetIndex) {
    Actor& monster = actors_[monsterIndex];
    monster.awake = true;
    monster.target = targetIndex;
    monster.cooldown = static_cast<int>(rng_.uniformInt(10, 30));
  }

  // A player fired: monsters that hear it wake, as Doom's sound propagation does, roughly; in a
  // deathmatch the other players hear it too and come to see.
  void noise(const Actor& shooter, int shooterIndex) {
    if (scenario_.mode == Mode::kDeathmatch) {
      for (size_t i = 0; i < actors_.size(); ++i) {
        Actor& player = actors_[i];
        if (player.role != Role::kPlayer || !player.alive || static_cast<int>(i) == shooterIndex)
          continue;
        if (glm::distance(flat(player.pos), flat(shooter.pos)) > kHearingRange) continue;
        if (player.heard != shooterIndex || tick_ - player.heardTick > 2 * kTicsPerSecond) {
          player.replanAt = std::min(player.replanAt, tick_ + 5);  // soon, not all on one tick
        }
        player.heard = shooterIndex;
        player.heardTick = tick_;
      }
    }
    for (size_t i = 0; i < actors_.size(); ++i) {
      Actor& monster = actors_[i];
      if (monster.role != Role::kMonster || !monster.alive || monster.awake || monster.ambush)
        continue;
      // Doom's sound floods through open sectors; ours reaches the shooter's zone and whoever
      // stands in sight close by, so a map's monsters are met as the players explore it.
      const double distance = glm::distance(flat(monster.pos), flat(shooter.pos));
      if (distance > 1000) continue;
      if (monster.zone == shooter.zone ||
          (distance < 600 && spatial_.lineOfSight(eye(monster), eye(shooter)))) {
        wake(static_cast<int>(i), shooterIndex);
      }
    }
  }

  // A player saw someone for the first time in a while: a warning or a greeting.
  void noticed(int playerIndex, int otherIndex) {
    Actor& player = actors_[playerIndex];
    const Actor& other = actors_[otherIndex];
    const int partner = partnerOf(playerIndex);
    if (other.role == Role::kMonster) {
      if (partner < 0 || player.warnedOf.count(other.kindName)) return;
      player.warnedOf.insert(other.kindName);
      talk(playerIndex, partner, Situation::kWarning, other.kindName);
    }
  }

  int partnerOf(int playerIndex) const {
    if (scenario_.mode == Mode::kDeathmatch) return -1;
    int best = -1;
    double bestDistance = 1e18;
    for (size_t j = 0; j < actors_.size(); ++j) {
      if (static_cast<int>(j) == playerIndex || actors_[j].role != Role::kPlayer ||
          !actors_[j].alive)
        continue;
      const double distance = glm::distance(actors_[playerIndex].pos, actors_[j].pos);
      if (distance < bestDistance) {
        bestDistance = distance;
        best = static_cast<int>(j);
      }
    }
    return best;
  }

  // ---- Talk ---------------------------------------------------------------------------------

  void schedule(PendingLine line) {
    if (line.speaker < 0) return;
    lines_.push_back(std::move(line));
  }

  void talk(int speaker, int to, Situation situation, const std::string& kind) {
    Actor& actor = actors_[speaker];
    if (tick_ < actor.talkAfter) return;
    actor.talkAfter = tick_ + kTalkCooldown;
    const std::string name = to >= 0 ? actors_[to].name : "";
    schedule(
        {tick_ + 1, speaker, to, lineFor(situation, rng_, name, kind), situation, kind, false});
  }

  void sayLines() {
    for (size_t i = 0; i < lines_.size();) {
      if (lines_[i].tick > tick_) {
        ++i;
        continue;
      }
      const PendingLine line = lines_[i];
      lines_.erase(lines_.begin() + static_cast<long>(i));
      Actor& speaker = actors_[line.speaker];
      if (!speaker.alive || line.text.empty()) continue;
      const int b = line.to >= 0 ? actors_[line.to].entity : -1;
      logger_.event("say", speaker.entity, b).text = line.text;
      beat(line.speaker, "conversation", b, line.text);
      speaker.talkAfter = std::max(speaker.talkAfter, tick_ + kReplyDelay);
      if (!line.reply && line.to >= 0 && actors_[line.to].role == Role::kPlayer) {
        const std::string reply = replyFor(line.situation, rng_, speaker.name, line.kind);
        if (!reply.empty()) {
          schedule({tick_ + kReplyDelay + static_cast<int>(rng_.uniformInt(0, 20)), line.to,
                    line.speaker, reply, line.situation, line.kind, true});
          actors_[line.to].talkAfter = tick_ + kTalkCooldown;
        }
      }
    }
  }

  void meetings() {
    for (size_t i = 0; i < actors_.size(); ++i) {
      Actor& a = actors_[i];
      if (a.role != Role::kPlayer || !a.alive) continue;
      for (size_t j = i + 1; j < actors_.size(); ++j) {
        Actor& b = actors_[j];
        if (b.role != Role::kPlayer || !b.alive) continue;
        const bool near =
            glm::distance(a.pos, b.pos) < kMeetDistance && spatial_.lineOfSight(eye(a), eye(b));
        if (!near) continue;
        const bool firstTime = !a.met.count(static_cast<int>(j));
        const bool reunion = tick_ - std::max(a.lastMeetTick, b.lastMeetTick) > 25 * kTicsPerSecond;
        if (firstTime || reunion) {
          for (const ScriptedLine& line : scenario_.lines) {
            if (line.atSeconds) continue;
            const int speaker = actorOf(line.speaker), to = actorOf(line.to);
            if ((speaker == static_cast<int>(i) && to == static_cast<int>(j)) ||
                (speaker == static_cast<int>(j) && to == static_cast<int>(i))) {
              if (firstTime)
                schedule({tick_ + 1, speaker, to, line.text, Situation::kGreeting, "", true});
            }
          }
          if (scenario_.mode == Mode::kCoop && (reunion || firstTime)) {
            talk(static_cast<int>(i), static_cast<int>(j), Situation::kGreeting, "");
          }
        } else if (scenario_.mode == Mode::kCoop && a.seeing.empty() && b.seeing.empty() &&
                   tick_ - std::max(a.lastFiredTick, b.lastFiredTick) > 20 * kTicsPerSecond &&
                   rng_.chance(0.002)) {
          // A quiet stretch together: they talk about it.
          talk(static_cast<int>(i), static_cast<int>(j), Situation::kQuiet, "");
        }
        a.met.insert(static_cast<int>(j));
        b.met.insert(static_cast<int>(i));
        a.lastMeetTick = b.lastMeetTick = tick_;
      }
    }
  }

  // ---- Players ----------------------------------------------------------------------------

  double moveSpeed(const Actor& actor) const {
    switch (actor.spec->personality) {
      case Personality::kCautious:
        return 8;
      case Personality::kSteady:
        return 9.5;
      case Personality::kReckless:
        return 11;
    }
    return 9;
  }

  int closestVisibleEnemy(int index) const {
    const Actor& actor = actors_[index];
    int best = -1;
    double bestDistance = 1e18;
    for (int j : actor.seeing) {
      const Actor& other = actors_[j];
      if (!other.alive || !enemies(actor, other)) continue;
      const double distance = glm::distance(actor.pos, other.pos);
      if (distance < bestDistance) {
        bestDistance = distance;
        best = j;
      }
    }
    return best;
  }

  void thinkPlayer(int index) {
    if (index == 0 && tick_ >= kTicsPerSecond) meetings();
    Actor& actor = actors_[index];
    const int enemy = closestVisibleEnemy(index);
    pickUpItems(index);
    if (enemy >= 0 && worthFighting(index, enemy)) {
      fight(index, enemy);
      return;
    }
    if (actor.health < 35 && actor.spec->personality != Personality::kReckless &&
        tick_ >= actor.talkAfter) {
      const int partner = partnerOf(index);
      if (partner >= 0 && rng_.chance(0.01)) talk(index, partner, Situation::kHurt, "");
    }
    if (actor.step >= actor.path.size() && actor.goalItem >= 0) {
      actor.unreachable.insert(actor.goalItem);  // at the end of the path and still not in reach
      actor.goalItem = -1;
    }
    if (actor.step >= actor.path.size() && actor.goalZone >= 0) {
      actor.visited.insert(actor.goalZone);  // reached its middle, whichever zone that lies in
      actor.goalZone = -1;
    }
    if (tick_ >= actor.replanAt || actor.step >= actor.path.size()) chooseGoal(index);
    followPath(index, moveSpeed(actor));
  }

  // A bot fights what it can hurt: with only its fists it leaves far enemies alone, and it
  // gives up on an enemy it has not hit for a while (out of reach on a ledge, say).
  bool worthFighting(int index, int enemyIndex) {
    Actor& actor = actors_[index];
    if (tick_ < actor.ignoreUntil[enemyIndex]) return false;
    const double distance = glm::distance(actor.pos, actors_[enemyIndex].pos);
    chooseWeapon(actor, distance);
    const double reach = actor.spec->personality == Personality::kReckless ? 400 : 160;
    if (actor.weapon->melee && distance > reach) return false;
    if (actor.fighting != enemyIndex) {
      actor.fighting = enemyIndex;
      actor.fightSince = tick_;
      actor.lastHitTick = tick_;
    }
    if (tick_ - actor.lastHitTick > 8 * kTicsPerSecond) {
      actor.ignoreUntil[enemyIndex] = tick_ + 12 * kTicsPerSecond;
      actor.fighting = -1;
      return false;
    }
    return true;
  }

  void turnToward(Actor& actor, double heading, double maxTurn) {
    const double delta = angleDelta(actor.angle, heading);
    actor.angle = normalized(actor.angle + std::clamp(delta, -maxTurn, maxTurn));
  }

  void fight(int index, int enemyIndex) {
    Actor& actor = actors_[index];
    const Actor& enemy = actors_[enemyIndex];
    chooseWeapon(actor, glm::distance(actor.pos, enemy.pos));
    const double heading = headingTo(flat(actor.pos), flat(enemy.pos));
    turnToward(actor, heading, 8 + 10 * actor.spec->skill);
    const double distance = glm::distance(flat(actor.pos), flat(enemy.pos));
    // Keep a distance that suits the personality, strafing now and then.
    double want = 320;
    if (actor.spec->personality == Personality::kReckless) want = actor.weapon->melee ? 40 : 160;
    if (actor.spec->personality == Personality::kCautious) want = 480;
    dvec2 direction(std::cos(radians(heading)), std::sin(radians(heading)));
    dvec2 move(0, 0);
    if (distance > want + 64) move += direction;
    if (distance < want - 64) move -= direction;
    if ((tick_ / 40 + index) % 2)
      move += dvec2(-direction.y, direction.x) * 0.6;
    else
      move -= dvec2(-direction.y, direction.x) * 0.6;
    if (glm::length(move) > 0) walk(actor, glm::normalize(move) * (moveSpeed(actor) * 0.7));
    if (actor.cooldown == 0 && std::abs(angleDelta(actor.angle, heading)) < 12)
      fire(index, enemyIndex);
  }

  int& ammoOf(Actor& actor, Ammo ammo) { return actor.ammo[static_cast<size_t>(ammo)]; }

  bool canUse(Actor& actor, const Weapon& weapon) {
    return actor.weapons.count(weapon.name) &&
           (weapon.ammo == Ammo::kNone || ammoOf(actor, weapon.ammo) >= weapon.ammoPerShot);
  }

  void chooseWeapon(Actor& actor, double distance) {
    const Weapon* best = &fist();
    for (const auto name : actor.weapons) {
      const Weapon* weapon = weaponNamed(name);
      if (!weapon || !canUse(actor, *weapon)) continue;
      if (weapon->splashRadius > 0 && distance < weapon->splashRadius + 32) continue;
      if (weapon->melee && distance > 96 && best != &fist()) continue;
      if (weapon->rank > best->rank) best = weapon;
    }
    actor.weapon = best;
  }

  void fire(int index, int targetIndex) {
    Actor& actor = actors_[index];
    const Weapon& weapon = *actor.weapon;
    Actor& target = actors_[targetIndex];
    const double distance = glm::distance(flat(actor.pos), flat(target.pos));
    if (weapon.melee && distance > weapon.range + target.body.radius) return;
    if (weapon.ammo != Ammo::kNone) ammoOf(actor, weapon.ammo) -= weapon.ammoPerShot;
    actor.cooldown = weapon.refire;
    actor.lastFiredTick = tick_;
    Event& shot = logger_.event("shoot", actor.entity, target.entity);
    shot.weapon = std::string(weapon.name);
    noise(actor, index);
    if (weapon.projectileSpeed > 0) {
      launch(index, targetIndex, weapon.projectileSpeed, weapon.damageUnit, weapon.splashRadius,
             std::string(weapon.name) == "rocket launcher" ? "rocket"
             : std::string(weapon.name) == "plasma gun"    ? "plasma"
                                                           : "bfg ball",
             std::string(weapon.name));
      return;
    }
    // Each pellet strays by the weapon's spread and the bot's aim; it hits when it strays less
    // than the target's half-width seen from here.
    const double aimError = (1.0 - actor.spec->skill) * 4.0 + 0.5;
    const double halfWidth = degrees(std::atan2(target.body.radius, std::max(distance, 1.0)));
    int damage = 0;
    for (int p = 0; p < weapon.pellets; ++p) {
      const double stray =
          rng_.uniform(-1, 1) * weapon.spreadDegrees + rng_.uniform(-1, 1) * aimError;
      if (weapon.melee || std::abs(stray) < halfWidth) {
        damage += weapon.damageUnit * static_cast<int>(rng_.uniformInt(1, weapon.damageRolls));
      }
    }
    if (damage > 0) hurt(targetIndex, index, damage, std::string(weapon.name));
  }

  void hurt(int victimIndex, int attackerIndex, int damage, const std::string& weapon) {
    Actor& victim = actors_[victimIndex];
    if (!victim.alive) return;
    if (victim.invulnerable && victim.shieldUntil > tick_) damage = 0;
    if (victim.armor > 0 && damage > 0) {
      const int absorbed = std::min(victim.armor, static_cast<int>(damage * victim.armorFactor));
      victim.armor -= absorbed;
      damage -= absorbed;
    }
    Actor& attacker = actors_[attackerIndex];
    if (attacker.fighting == victimIndex) attacker.lastHitTick = tick_;
    Event& hit = logger_.event("hit", attacker.entity, victim.entity);
    hit.damage = damage;
    if (!weapon.empty()) hit.weapon = weapon;
    victim.health -= damage;
    if (victim.role == Role::kMonster && attackerIndex != victimIndex &&
        (!victim.awake || rng_.chance(0.3)) && attacker.alive) {
      victim.awake = true;
      victim.target = attackerIndex;
    }
    if (victim.health <= 0) die(victimIndex, attackerIndex, weapon);
  }

  void die(int victimIndex, int killerIndex, const std::string& weapon) {
    Actor& victim = actors_[victimIndex];
    Actor& killer = actors_[killerIndex];
    victim.alive = false;
    victim.path.clear();
    Event& kill = logger_.event("kill", killer.entity, victim.entity);
    if (!weapon.empty()) kill.weapon = weapon;
    logger_.event("die", victim.entity, killer.entity);
    for (int j : victim.seeing) logger_.event("see", victim.entity, actors_[j].entity).on = false;
    victim.seeing.clear();
    for (Actor& other : actors_) {
      if (other.seeing.erase(victimIndex))
        logger_.event("see", other.entity, victim.entity).on = false;
      if (other.target == victimIndex) other.target = -1;
    }
    if (victim.role == Role::kPlayer) {
      victim.respawnAt = tick_ + kRespawnTics;
      beat(victimIndex, "death", killer.entity,
           killer.role == Role::kPlayer ? killer.name : killer.kindName);
      const int partner = partnerOf(victimIndex);
      if (partner >= 0) talk(partner, victimIndex, Situation::kPartnerDown, "");
    }
    if (killer.role == Role::kPlayer && killerIndex != victimIndex) {
      beat(killerIndex, "kill", victim.entity,
           victim.role == Role::kPlayer ? victim.name : victim.kindName);
      if (victim.role == Role::kPlayer) {
        talk(killerIndex, victimIndex, Situation::kFragged, "");
      } else if (rng_.chance(0.35)) {
        talk(killerIndex, partnerOf(killerIndex), Situation::kTaunt, victim.kindName);
      }
    }
  }

  void respawn(int index) {
    Actor& actor = actors_[index];
    actor.alive = true;
    actor.health = 100;
    actor.armor = 0;
    actor.armorFactor = 0;
    actor.weapons = {"fist", "pistol"};
    actor.ammo = {};
    ammoOf(actor, Ammo::kBullets) = 50;
    actor.weapon = &pistol();
    actor.shieldUntil = 0;
    actor.invulnerable = false;
    actor.path.clear();
    actor.goalItem = actor.goalZone = -1;
    if (scenario_.mode == Mode::kDeathmatch && !deathmatchStarts_.empty()) {
      const world::Thing& start = *deathmatchStarts_[static_cast<size_t>(
          rng_.uniformInt(0, static_cast<int64_t>(deathmatchStarts_.size()) - 1))];
      actor.pos = dvec3(start.x, start.y, floorAt({start.x, start.y}));
      actor.angle = normalized(start.angle);
    } else {
      actor.pos = actor.start;
      actor.angle = actor.startAngle;
    }
    actor.zone = zoneAt(flat(actor.pos));
    logger_.event("spawn", actor.entity);
  }

  void pickUpItems(int index) {
    Actor& actor = actors_[index];
    for (Item& item : items_) {
      if (!item.present) continue;
      if (glm::distance(flat(actor.pos), flat(item.pos)) > kPickupReach) continue;
      if (std::abs(actor.pos.z - item.pos.z) > 32) continue;
      if (!takes(actor, *item.pickup)) continue;
      item.present = false;
      if (scenario_.mode == Mode::kDeathmatch) item.respawnAt = tick_ + 30 * kTicsPerSecond;
      logger_.event("pickup", actor.entity, item.entity);
      EntityState gone = result_.session.entities[item.entity].initial;
      gone.present = false;
      logger_.update(item.entity, gone);
      if (item.pickup->shieldSeconds > 0) {
        logger_.event("shield", actor.entity).on = true;
        beat(index, "powerup", item.entity, std::string(item.kind->name));
        talk(index, partnerOf(index), Situation::kShielded, "");
      }
      if (item.pickup->weapon && item.pickup->weapon->rank > actor.weapon->rank) {
        talk(index, partnerOf(index), Situation::kNewWeapon, std::string(item.kind->name));
      }
      if (actor.goalItem == item.entity) actor.replanAt = tick_;
    }
  }

  // Applies a pickup; false when the player has no use for it (Doom leaves such items lying).
  bool takes(Actor& actor, const Pickup& pickup) {
    bool used = false;
    if (pickup.weapon && !actor.weapons.count(pickup.weapon->name)) {
      actor.weapons.insert(pickup.weapon->name);
      if (pickup.weapon->rank > actor.weapon->rank) actor.weapon = pickup.weapon;
      used = true;
    }
    if (pickup.ammo != Ammo::kNone) {
      int& ammo = ammoOf(actor, pickup.ammo);
      if (ammo < 200) {
        ammo = std::min(200, ammo + pickup.ammoAmount);
        used = true;
      }
    }
    if (pickup.health > 0 && actor.health < pickup.healthLimit) {
      actor.health = std::min(pickup.healthLimit, actor.health + pickup.health);
      used = true;
    }
    if (pickup.armor > 0) {
      if (pickup.armorLimit > 0 && actor.armor < pickup.armorLimit) {
        actor.armor = std::min(pickup.armorLimit, actor.armor + pickup.armor);
        actor.armorFactor = std::max(actor.armorFactor, pickup.armorFactor);
        used = true;
      } else if (pickup.armorLimit == 0 && actor.armor < pickup.armor) {
        actor.armor = pickup.armor;
        actor.armorFactor = pickup.armorFactor;
        used = true;
      }
    }
    if (pickup.shieldSeconds > 0) {
      actor.shieldUntil = tick_ + pickup.shieldSeconds * kTicsPerSecond;
      actor.invulnerable = pickup.invulnerable;
      used = true;
    }
    if (pickup.key && actor.keys.insert(std::string(pickup.kind)).second) used = true;
    return used;
  }

  void updateShields() {
    for (Actor& actor : actors_) {
      if (actor.shieldUntil == tick_) {
        logger_.event("shield", actor.entity).on = false;
        actor.invulnerable = false;
      }
    }
  }

  void respawnItems() {
    for (Item& item : items_) {
      if (item.present || item.respawnAt != tick_) continue;
      item.present = true;
      logger_.event("spawn", item.entity);
      logger_.update(item.entity, result_.session.entities[item.entity].initial);
    }
  }

  // ---- Goals and paths --------------------------------------------------------------------

  bool wants(const Actor& actor, const Item& item) const {
    const Pickup& pickup = *item.pickup;
    if (pickup.weapon) return !actor.weapons.count(pickup.weapon->name);
    if (pickup.health > 0)
      return actor.health < std::min(pickup.healthLimit,
                                     actor.spec->personality == Personality::kCautious ? 80 : 60);
    if (pickup.armor > 0) return actor.armor < 50;
    if (pickup.shieldSeconds > 0) return true;
    if (pickup.ammo != Ammo::kNone) return actor.ammo[static_cast<size_t>(pickup.ammo)] < 20;
    return pickup.key;
  }

  bool planTo(Actor& actor, dvec3 goal) {
    const int from = world_.nav.nearestNode(spatial_, actor.pos);
    const int to = world_.nav.nearestNode(spatial_, goal);
    if (from == world::kNoIndex || to == world::kNoIndex) return false;
    std::vector<int> path = world_.nav.path(from, to);
    if (path.size() < 2) return false;  // unreachable, or already there
    for (const int node : path) {
      if (actor.badNodes.count(node)) return false;  // it got stuck there before
    }
    actor.path = std::move(path);
    actor.step = 0;
    actor.closest = 1e18;
    actor.closerSince = tick_;
    actor.lastGoalDistance = 1e18;
    return true;
  }

  // Deathmatch: go where shots were heard, or after the nearest other player now and then.
  // armed: only when the bot feels ready for a fight (a good weapon, or plenty of health);
  // otherwise it first gets what it needs.
  bool hunt(int index, bool armed) {
    Actor& actor = actors_[index];
    const bool ready = actor.weapon->rank >= 4 || actor.health >= 80;  // a shotgun or better
    if (armed && (!ready || actor.health < 40)) return false;
    if (actor.heard >= 0 && tick_ - actor.heardTick < 3 * kTicsPerSecond &&
        actors_[actor.heard].alive && planTo(actor, actors_[actor.heard].pos)) {
      actor.replanAt = tick_ + kTicsPerSecond;
      return true;
    }
    const double eagerness = actor.spec->personality == Personality::kCautious ? 0.4 : 0.75;
    if (!rng_.chance(armed ? eagerness : eagerness / 2)) return false;
    int prey = -1;
    double nearest = 1e18;
    for (size_t j = 0; j < actors_.size(); ++j) {
      if (static_cast<int>(j) == index || actors_[j].role != Role::kPlayer || !actors_[j].alive)
        continue;
      const double distance = glm::distance(actor.pos, actors_[j].pos);
      if (distance < nearest) {
        nearest = distance;
        prey = static_cast<int>(j);
      }
    }
    if (prey < 0 || !planTo(actor, actors_[prey].pos)) return false;
    actor.replanAt = tick_ + 2 * kTicsPerSecond;  // the prey moves
    return true;
  }

  void chooseGoal(int index) {
    Actor& actor = actors_[index];
    actor.replanAt = tick_ + 4 * kTicsPerSecond;
    actor.goalItem = -1;
    if (scenario_.mode == Mode::kDeathmatch && hunt(index, /*armed=*/true)) return;
    // Something worth picking up not too far away.
    std::vector<std::pair<double, const Item*>> wanted;
    for (const Item& item : items_) {
      if (!item.present || !wants(actor, item) || actor.unreachable.count(item.entity)) continue;
      const double distance = glm::distance(flat(actor.pos), flat(item.pos));
      if (distance < 1500) wanted.emplace_back(distance, &item);
    }
    std::sort(wanted.begin(), wanted.end(), [](auto& a, auto& b) { return a.first < b.first; });
    for (size_t k = 0; k < std::min<size_t>(wanted.size(), 3); ++k) {
      if (planTo(actor, wanted[k].second->pos)) {
        actor.goalItem = wanted[k].second->entity;
        return;
      }
      actor.unreachable.insert(wanted[k].second->entity);
    }
    if (scenario_.mode == Mode::kDeathmatch && hunt(index, /*armed=*/false)) return;
    // In a team, stay within reach of the partner.
    const int partner = partnerOf(index);
    if (partner >= 0 && glm::distance(actor.pos, actors_[partner].pos) > 600 &&
        actor.spec->personality != Personality::kReckless && planTo(actor, actors_[partner].pos)) {
      return;
    }
    // Explore: the nearest zone not yet visited, else any zone.
    const auto& zones = world_.zones.zones;
    std::vector<std::pair<double, int>> candidates;
    for (size_t z = 0; z < zones.size(); ++z) {
      if (actor.unreachable.count(-1 - static_cast<int>(z))) continue;
      const double distance = glm::distance(flat(actor.pos), zones[z].centre);
      const bool fresh = !actor.visited.count(static_cast<int>(z));
      candidates.emplace_back(distance + (fresh ? 0 : 1e6) + rng_.uniform(0, 200),
                              static_cast<int>(z));
    }
    std::sort(candidates.begin(), candidates.end());
    for (size_t k = 0; k < std::min<size_t>(candidates.size(), 4); ++k) {
      const world::Zone& zone = zones[candidates[k].second];
      // The zone's centre may lie in a wall; aim at its nearest walkable point.
      const dvec2 c = zone.centre;
      if (planTo(actor, dvec3(c, floorAt(c)))) {
        actor.goalZone = candidates[k].second;
        return;
      }
      actor.unreachable.insert(-1 - candidates[k].second);
    }
    // Nothing in particular: wander to some walkable spot.
    const auto& nodes = world_.nav.nodes;
    for (int attempt = 0; attempt < 6 && !nodes.empty(); ++attempt) {
      const auto& node =
          nodes[static_cast<size_t>(rng_.uniformInt(0, static_cast<int64_t>(nodes.size()) - 1))];
      if (glm::distance(flat(node.position), flat(actor.pos)) < 2000 &&
          planTo(actor, node.position))
        return;
    }
    actor.path.clear();
    // What was out of reach may be reachable later (a door opened, a lift came down).
    if (tick_ % (30 * kTicsPerSecond) < 5) {
      actor.unreachable.clear();
      actor.badNodes.clear();
    }
  }

  // The link of the nav edge between two consecutive path nodes.
  const world::NavEdge* edgeBetween(int from, int to) const {
    const auto& nav = world_.nav;
    for (uint32_t e = nav.firstEdge[from]; e < nav.firstEdge[from + 1]; ++e) {
      if (nav.edges[e].to == to) return &nav.edges[e];
    }
    return nullptr;
  }

  void followPath(int index, double speed) {
    Actor& actor = actors_[index];
    if (actor.step >= actor.path.size()) {
      roam(actor, speed);
      return;
    }
    const auto& nodes = world_.nav.nodes;
    // Skip nodes already reached; a teleporter's node takes the walker to its destination.
    while (actor.step < actor.path.size() &&
           glm::distance(flat(actor.pos), flat(nodes[actor.path[actor.step]].position)) < 20) {
      if (actor.step + 1 < actor.path.size()) {
        const world::NavEdge* edge =
            edgeBetween(actor.path[actor.step], actor.path[actor.step + 1]);
        if (edge && edge->link == world::NavLink::kTeleport) {
          const dvec3 destination = nodes[actor.path[actor.step + 1]].position;
          if (bumpsInto(actor, flat(destination))) break;  // someone stands on it: wait
          actor.pos = dvec3(flat(destination), floorAt(flat(destination)));
          ++actor.step;
        }
      }
      ++actor.step;
      actor.closest = 1e18;
      actor.closerSince = tick_;
    }
    if (actor.step >= actor.path.size()) {
      roam(actor, speed);
      return;
    }
    // Open doors and call lifts on the way.
    for (size_t k = actor.step; k + 1 < actor.path.size() && k < actor.step + 4; ++k) {
      const world::NavEdge* edge = edgeBetween(actor.path[k], actor.path[k + 1]);
      if (edge && (edge->link == world::NavLink::kDoor || edge->link == world::NavLink::kLift)) {
        startMover(edge->sector, index);
      }
    }
    const dvec2 next = flat(nodes[actor.path[actor.step]].position);
    const dvec2 delta = next - flat(actor.pos);
    const double distance = glm::length(delta);
    const double heading = headingTo(flat(actor.pos), next);
    turnToward(actor, heading, 15);
    const dvec3 before = actor.pos;
    walk(actor, delta / std::max(distance, 1e-9) * std::min(speed, distance));
    if (glm::distance(before, actor.pos) < 0.5) {
      // Caught on a corner or another body: sidestep, as a player would.
      const double side = radians(heading + ((tick_ / 12) % 2 ? 90 : -90));
      walk(actor, dvec2(std::cos(side), std::sin(side)) * speed * 0.5);
    }
    // No headway toward the next node for two seconds: that way is blocked (a closed door, a
    // lift that is up, a ledge); find another goal.
    if (distance < actor.closest - 8) {
      actor.closest = distance;
      actor.closerSince = tick_;
    } else if (tick_ - actor.closerSince > 2 * kTicsPerSecond) {
      actor.badNodes.insert(actor.path[actor.step]);
      if (actor.goalItem >= 0) actor.unreachable.insert(actor.goalItem);
      if (actor.goalZone >= 0) actor.unreachable.insert(-1 - actor.goalZone);
      actor.replanAt = tick_;
      actor.closest = 1e18;
      actor.closerSince = tick_;
    }
  }

  // No path anywhere (a start the navigation graph does not reach, say): walk ahead and turn
  // away from walls until the graph takes over again.
  void roam(Actor& actor, double speed) {
    const dvec3 before = actor.pos;
    const double heading = radians(actor.angle);
    walk(actor, dvec2(std::cos(heading), std::sin(heading)) * speed * 0.6);
    if (glm::distance(before, actor.pos) < 0.5) {
      actor.angle = normalized(actor.angle + (rng_.chance(0.5) ? 1 : -1) * rng_.uniform(45, 135));
    }
  }

  void walk(Actor& actor, dvec2 delta) {
    const world::MoveResult moved = spatial_.move(actor.pos, delta, actor.body);
    if (spatial_.sectorAt(flat(moved.position)) == world::kNoIndex) return;
    if (bumpsInto(actor, flat(moved.position))) return;
    actor.pos = moved.position;
  }

  // Solid bodies do not pass through each other.
  bool bumpsInto(const Actor& actor, dvec2 to) const {
    for (const Actor& other : actors_) {
      if (&other == &actor || !other.alive) continue;
      const double reach = actor.body.radius + other.body.radius;
      const double now = glm::distance(flat(actor.pos), flat(other.pos));
      const double then = glm::distance(to, flat(other.pos));
      if (then < reach && then < now) return true;
    }
    return false;
  }

  void trackZone(Actor& actor) {
    if (!actor.alive) return;
    const int zone = zoneAt(flat(actor.pos));
    if (zone == world::kNoIndex || zone == actor.zone) {
      actor.zoneCandidateTics = 0;
      return;
    }
    // A zone counts once the actor has been in it for a few tics, so hovering on a threshold
    // is not a string of scene changes.
    if (zone != actor.zoneCandidate) {
      actor.zoneCandidate = zone;
      actor.zoneCandidateTics = 0;
    }
    if (++actor.zoneCandidateTics < 4) return;
    Event& enter = logger_.event("enter", actor.entity);
    enter.zone = zone;
    enter.from = actor.zone;
    enter.via = passageKind(actor.zone, zone);
    actor.zone = zone;
    actor.visited.insert(zone);
    actor.zoneCandidateTics = 0;
    if (actor.role == Role::kPlayer && actor.goalZone == zone) actor.replanAt = tick_;
  }

  std::string passageKind(int from, int to) const {
    if (from < 0) return "opening";
    const int a = std::min(from, to), b = std::max(from, to);
    for (const world::Passage& passage : world_.zones.passages) {
      if (passage.zoneA == a && passage.zoneB == b) return world::passageKindName(passage.kind);
    }
    return "teleport";
  }

  // ---- Monsters ---------------------------------------------------------------------------

  void thinkMonster(int index) {
    Actor& monster = actors_[index];
    if (monster.target < 0 || !actors_[monster.target].alive) {
      monster.target = nearestPlayer(monster);
      if (monster.target < 0) return;
    }
    const Actor& target = actors_[monster.target];
    const double distance = glm::distance(flat(monster.pos), flat(target.pos));
    const double heading = headingTo(flat(monster.pos), flat(target.pos));
    const MonsterAttack& attack = *monster.attack;
    const bool sees = monster.seeing.count(monster.target) > 0;
    if (monster.cooldown == 0 && sees) {
      const bool inReach = distance < monster.body.radius + target.body.radius + 48;
      if (inReach && attack.meleeUnit > 0) {
        monster.angle = heading;
        logger_.event("shoot", monster.entity, target.entity).weapon = "claws";
        hurt(monster.target, index,
             attack.meleeUnit * static_cast<int>(rng_.uniformInt(1, attack.meleeRolls)), "claws");
        monster.cooldown =
            attack.refire / 2 + static_cast<int>(rng_.uniformInt(0, attack.refire / 2));
        return;
      }
      // Ranged attacks come at random moments, more often close up.
      if ((attack.hitscanPellets > 0 || attack.projectileUnit > 0) &&
          rng_.chance(distance < 600 ? 0.12 : 0.05)) {
        monster.angle = heading;
        monster.cooldown = attack.refire + static_cast<int>(rng_.uniformInt(0, attack.refire));
        if (attack.projectileUnit > 0) {
          logger_.event("shoot", monster.entity, target.entity).weapon =
              std::string(attack.projectile);
          launch(index, monster.target, attack.projectileSpeed, attack.projectileUnit, 0,
                 std::string(attack.projectile), std::string(attack.projectile));
        } else {
          logger_.event("shoot", monster.entity, target.entity).weapon = "bullets";
          int damage = 0;
          const double halfWidth = degrees(std::atan2(target.body.radius, std::max(distance, 1.0)));
          for (int p = 0; p < attack.hitscanPellets; ++p) {
            if (std::abs(rng_.uniform(-22.5, 22.5)) < halfWidth * 2.5)
              damage += 3 * static_cast<int>(rng_.uniformInt(1, 5));
          }
          if (damage > 0) hurt(monster.target, index, damage, "bullets");
        }
        return;
      }
    }
    chase(monster, heading);
  }

  int nearestPlayer(const Actor& monster) const {
    int best = -1;
    double bestDistance = 2000;
    for (size_t j = 0; j < actors_.size(); ++j) {
      if (actors_[j].role != Role::kPlayer || !actors_[j].alive) continue;
      const double distance = glm::distance(monster.pos, actors_[j].pos);
      if (distance < bestDistance) {
        bestDistance = distance;
        best = static_cast<int>(j);
      }
    }
    return best;
  }

  // Doom's chase: walk in one of eight directions toward the target for a while; when blocked,
  // try the others.
  void chase(Actor& monster, double heading) {
    const double speed = monster.kind->speed * 0.4 + 1;
    if (monster.moveCount <= 0) {
      monster.moveDir = std::round(heading / 45) * 45;
      monster.moveCount = static_cast<int>(rng_.uniformInt(8, 30));
    }
    --monster.moveCount;
    static constexpr double kTurns[] = {0, 45, -45, 90, -90, 135, -135, 180};
    for (const double turn : kTurns) {
      const double direction = normalized(monster.moveDir + turn);
      const dvec2 delta(std::cos(radians(direction)) * speed, std::sin(radians(direction)) * speed);
      const dvec3 before = monster.pos;
      walk(monster, delta);
      if (glm::distance(before, monster.pos) > speed * 0.5) {
        monster.moveDir = direction;
        turnToward(monster, direction, 20);
        return;
      }
      monster.pos = before;
      monster.moveCount = 0;
    }
  }

  // ---- Projectiles ------------------------------------------------------------------------

  void launch(int ownerIndex, int targetIndex, double speed, int damageUnit, double splash,
              const std::string& kind, const std::string& weapon) {
    const Actor& owner = actors_[ownerIndex];
    const Actor& target = actors_[targetIndex];
    Projectile projectile;
    projectile.owner = ownerIndex;
    projectile.pos = owner.pos + dvec3(0, 0, owner.body.height * 0.6);
    const dvec3 aim = centre(target) + dvec3(rng_.uniform(-16, 16), rng_.uniform(-16, 16), 0);
    projectile.velocity = glm::normalize(aim - projectile.pos) * speed;
    projectile.damageUnit = damageUnit;
    projectile.splash = splash;
    projectile.weapon = weapon;
    Entity entity;
    entity.id = fmt::format("p{}", nextProjectile_++);
    entity.entityClass = "projectile";
    entity.kind = kind;
    entity.initial.x = std::round(projectile.pos.x * 10) / 10;
    entity.initial.y = std::round(projectile.pos.y * 10) / 10;
    entity.initial.z = std::round(projectile.pos.z * 10) / 10;
    entity.initial.angle = normalized(std::round(headingTo(flat(projectile.pos), flat(aim))));
    entity.initial.zone = owner.zone;
    projectile.entity = logger_.spawn(tick_, entity);
    projectiles_.push_back(projectile);
  }

  void moveProjectiles() {
    for (Projectile& projectile : projectiles_) {
      if (!projectile.alive) continue;
      const dvec3 next = projectile.pos + projectile.velocity;
      int victim = -1;
      for (size_t j = 0; j < actors_.size(); ++j) {
        const Actor& actor = actors_[j];
        if (!actor.alive || static_cast<int>(j) == projectile.owner) continue;
        if (glm::distance(flat(next), flat(actor.pos)) < actor.body.radius + 8 &&
            next.z >= actor.pos.z - 8 && next.z <= actor.pos.z + actor.body.height + 8) {
          victim = static_cast<int>(j);
          break;
        }
      }
      const bool wall = victim < 0 && (!spatial_.lineOfSight(projectile.pos, next) ||
                                       spatial_.sectorAt(flat(next)) == world::kNoIndex);
      const bool tooLong =
          tick_ - result_.session.entities[projectile.entity].spawnTick > 10 * kTicsPerSecond;
      if (victim >= 0 || wall || tooLong) {
        projectile.alive = false;
        if (victim >= 0) {
          hurt(victim, projectile.owner,
               projectile.damageUnit * static_cast<int>(rng_.uniformInt(1, 8)), projectile.weapon);
        }
        if (projectile.splash > 0) explode(projectile, victim);
        EntityState gone = currentState(projectile);
        gone.present = false;
        logger_.update(projectile.entity, gone);
        continue;
      }
      projectile.pos = next;
      logger_.update(projectile.entity, currentState(projectile));
    }
    std::erase_if(projectiles_, [](const Projectile& p) { return !p.alive; });
  }

  void explode(const Projectile& projectile, int spared) {
    for (size_t j = 0; j < actors_.size(); ++j) {
      if (static_cast<int>(j) == spared || !actors_[j].alive) continue;
      const double distance =
          glm::distance(projectile.pos, centre(actors_[j])) - actors_[j].body.radius;
      if (distance < projectile.splash &&
          spatial_.lineOfSight(projectile.pos, centre(actors_[j]))) {
        hurt(static_cast<int>(j), projectile.owner,
             static_cast<int>(projectile.splash - std::max(0.0, distance)), projectile.weapon);
      }
    }
  }

  EntityState currentState(const Projectile& projectile) const {
    EntityState state = result_.session.entities[projectile.entity].initial;
    state.x = projectile.pos.x;
    state.y = projectile.pos.y;
    state.z = projectile.pos.z;
    state.angle = headingTo({0, 0}, flat(projectile.velocity));
    return state;
  }

  // with: the other party's entity, or -1.
  void beat(int actorIndex, std::string kind, int with, std::string detail) {
    const Actor& actor = actors_[actorIndex];
    if (actor.role != Role::kPlayer) return;
    const auto& entities = result_.session.entities;
    result_.truth.push_back({tick_, actor.spec->id, std::move(kind),
                             with >= 0 ? entities[static_cast<size_t>(with)].id : std::string(),
                             std::move(detail)});
  }

  const Scenario& scenario_;
  const world::World& world_;
  world::Spatial spatial_;  // our own copy: doors and lifts move in it
  Rng rng_;
  SimulationResult result_;
  Logger logger_;
  int tick_ = 0;
  std::vector<Actor> actors_;
  std::vector<Item> items_;
  std::vector<Projectile> projectiles_;
  std::vector<Mover> movers_;
  std::vector<int> moverOfSector_;
  std::vector<const world::Thing*> deathmatchStarts_;
  std::vector<PendingLine> lines_;
  int nextProjectile_ = 1;
};

}  // namespace

SimulationResult simulate(const Scenario& scenario, const world::World& world,
                          const std::string& wadLabel,
                          const std::function<void(int, int)>& progress) {
  return Simulation(scenario, world, wadLabel).run(progress);
}

}  // namespace gamecomic::sim
