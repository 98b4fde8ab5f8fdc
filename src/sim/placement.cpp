// Setting up a game: players, monsters and items placed, each an entity of the log.
#include "sim/placement.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sim/angles.h"
#include "sim/game.h"

namespace gamecomic::sim {
namespace {

namespace doomednum = world::doomednum;

std::vector<const world::Thing*> startsOfType(const Game& game, int lo, int hi) {
  std::vector<const world::Thing*> starts;
  for (const world::Thing& thing : game.world.map.things) {
    if (thing.type >= lo && thing.type <= hi) starts.push_back(&thing);
  }
  std::stable_sort(starts.begin(), starts.end(),
                   [](auto* a, auto* b) { return a->type < b->type; });
  return starts;
}

// A spot `ring` body widths from a start, inside the map, on about the start's floor.
glm::dvec2 besideStart(const Game& game, const world::Thing& start, int ring) {
  const glm::dvec2 at(start.x, start.y);
  for (int k = 0; k < 8; ++k) {
    const double heading = radians(90.0 + 45.0 * k);
    const glm::dvec2 spot = at + glm::dvec2(std::cos(heading), std::sin(heading)) * (40.0 * ring);
    if (game.spatial.sectorAt(spot) == world::kNoIndex ||
        !game.spatial.lineOfSight(glm::dvec3(at, game.floorAt(at) + 32),
                                  glm::dvec3(spot, game.floorAt(spot) + 32))) {
      continue;
    }
    if (std::abs(game.floorAt(spot) - game.floorAt(at)) <= world::kMaxStep) return spot;
  }
  return at;  // nowhere beside it: on the start itself, as Doom's coop players may be
}

void addItem(Game& game, const world::ThingKind& kind, const Pickup& pickup, glm::dvec2 at,
             double angle, std::string id) {
  Item item;
  item.kind = &kind;
  item.pickup = &pickup;
  item.pos = glm::dvec3(at, game.floorAt(at));
  Entity entity;
  entity.id = std::move(id);
  entity.entityClass = "item";
  entity.kind = std::string(kind.name);
  entity.initial.x = item.pos.x;
  entity.initial.y = item.pos.y;
  entity.initial.z = item.pos.z;
  entity.initial.angle = angle;
  entity.initial.zone = game.zoneAt(at);
  item.entity = game.logger.addEntity(entity);
  game.items.push_back(item);
}

void placeMonster(Game& game, const world::Thing& thing, const world::ThingKind& kind,
                  size_t thingIndex) {
  const glm::dvec2 at(thing.x, thing.y);
  Actor actor;
  actor.role = Role::kMonster;
  MonsterState& monster = actor.monster;
  monster.kind = &kind;
  monster.kindName = std::string(kind.name);
  actor.name = monster.kindName;
  monster.attack = &monsterAttack(kind.name);
  actor.body = {static_cast<double>(kind.radius), static_cast<double>(kind.height), world::kMaxStep,
                true};
  actor.pos = glm::dvec3(at, game.floorAt(at));
  actor.angle = normalized(thing.angle);
  actor.health = kind.health;
  monster.ambush = (thing.flags & world::kThingAmbush) != 0;
  actor.zone = game.zoneAt(at);
  monster.moveDir = actor.angle;
  Entity entity;
  entity.id = fmt::format("m{}", thingIndex);
  entity.entityClass = "monster";
  entity.kind = monster.kindName;
  entity.initial = game.stateOf(actor);
  actor.entity = game.logger.addEntity(entity);
  game.actors.push_back(std::move(actor));
}

}  // namespace

void placePlayers(Game& game) {
  const world::World& world = game.world;
  auto starts = startsOfType(game, doomednum::kPlayer1Start, doomednum::kPlayer4Start);
  // A player starts at the last start of its number in the map, as in Doom: the ones before
  // it are voodoo dolls, often shut in a closet to work the map's machinery (MAP20's).
  std::vector<const world::Thing*> last;
  for (size_t i = 0; i < starts.size(); ++i) {
    if (i + 1 == starts.size() || starts[i + 1]->type != starts[i]->type) last.push_back(starts[i]);
  }
  starts = std::move(last);
  game.deathmatchStarts =
      startsOfType(game, doomednum::kDeathmatchStart, doomednum::kDeathmatchStart);
  // A deathmatch start from which the navigation graph leads nowhere (MAP21's pits) would keep
  // a bot there: such starts are left out while others lead somewhere.
  std::vector<const world::Thing*> open;
  const int enough = std::min(200, static_cast<int>(world.nav.nodes.size() / 4));
  for (const world::Thing* start : game.deathmatchStarts) {
    const glm::dvec2 at(start->x, start->y);
    const int node = world.nav.nearestNode(game.spatial, glm::dvec3(at, game.floorAt(at)));
    if (node != world::kNoIndex && world.nav.reachableCount(node, enough) >= enough)
      open.push_back(start);
  }
  if (!open.empty()) game.deathmatchStarts = std::move(open);
  if (game.scenario.mode == Mode::kDeathmatch && !game.deathmatchStarts.empty())
    starts = game.deathmatchStarts;
  for (size_t i = 0; i < game.scenario.players.size(); ++i) {
    const PlayerSpec& spec = game.scenario.players[i];
    Actor actor;
    actor.role = Role::kPlayer;
    PlayerState& player = actor.player;
    player.spec = &spec;
    actor.name = spec.name;
    if (!starts.empty()) {
      const world::Thing& start = *starts[i % starts.size()];
      player.start = glm::dvec3(start.x, start.y, 0);
      // Players beyond the map's starts stand beside one, where there is floor to stand on.
      if (i >= starts.size())
        player.start = glm::dvec3(besideStart(game, start, static_cast<int>(i / starts.size())), 0);
      player.startAngle = normalized(start.angle);
    }
    player.start.z = game.floorAt(flat(player.start));
    actor.pos = player.start;
    actor.angle = player.startAngle;
    player.inventory.ammoOf(Ammo::kBullets) = 50;
    actor.zone = game.zoneAt(flat(actor.pos));
    player.route.visitedZones.insert(actor.zone);
    player.talkAfter = kTicsPerSecond;
    Entity entity;
    entity.id = spec.id;
    entity.entityClass = "player";
    entity.name = spec.name;
    entity.color = spec.color;
    entity.initial = game.stateOf(actor);
    actor.entity = game.logger.addEntity(entity);
    game.actors.push_back(std::move(actor));
  }
}

void placeThings(Game& game) {
  const world::World& world = game.world;
  const Scenario& scenario = game.scenario;
  for (size_t i = 0; i < world.map.things.size(); ++i) {
    const world::Thing& thing = world.map.things[i];
    const world::ThingKind* kind = world::thingKind(thing.type);
    if (!kind || !world::thingAppears(thing.flags, scenario.skill, true)) continue;
    const glm::dvec2 at(thing.x, thing.y);
    if (game.spatial.sectorAt(at) == world::kNoIndex) continue;
    if (kind->thingClass == world::ThingClass::kMonster) {
      if (scenario.monsters) placeMonster(game, thing, *kind, i);
    } else if (const Pickup* pickup = pickupFor(kind->name)) {
      addItem(game, *kind, *pickup, at, normalized(thing.angle), fmt::format("i{}", i));
    }
  }
  // The scenario's own items, after the map's.
  for (size_t i = 0; i < scenario.items.size(); ++i) {
    const PlacedItem& placed = scenario.items[i];
    const glm::dvec2 at(placed.x, placed.y);
    if (game.spatial.sectorAt(at) == world::kNoIndex) {
      throw InputError(placed.loc, fmt::format("the {} at ({}, {}) is not inside any sector of {}",
                                               placed.kind, placed.x, placed.y, scenario.map));
    }
    const world::ThingKind* kind = world::thingKindNamed(placed.kind);
    if (!kind)
      throw InputError(placed.loc, "the map format has no thing called '" + placed.kind + "'");
    addItem(game, *kind, *pickupFor(placed.kind), at, 0, fmt::format("s{}", i + 1));
  }
}

}  // namespace gamecomic::sim
