// A small world for the simulator's unit tests, with players and monsters placed by hand: a
// 1024x512 room (floor 0, ceiling 128) with a solid pillar at x 480..544, y 128..384.
#pragma once

#include <glm/vec2.hpp>
#include <string>
#include <string_view>

#include "sim/game.h"
#include "world/world.h"

namespace gamecomic::sim::testing {

inline world::World makeSmallWorld() {
  world::World world;
  world::Map& map = world.map;
  map.name = "MAP01";
  map.wadLabel = "test.wad";
  map.vertexes = {{0, 0},     {0, 512},   {1024, 512}, {1024, 0},
                  {480, 128}, {544, 128}, {544, 384},  {480, 384}};
  // The outer walls clockwise, so the room is on their right (front); the pillar's
  // counter-clockwise, so the room is in front of them too.
  const int ends[][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}};
  for (int i = 0; i < 8; ++i) {
    map.linedefs.push_back(
        {ends[i][0], ends[i][1], world::kLineBlocking, 0, 0, i, world::kNoIndex});
    map.sidedefs.push_back({0, 0, "-", "-", "WALL", 0});
  }
  map.sectors.push_back({0, 128, "FLOOR", "CEIL", 160, 0, 0});
  world.motions = world::sectorMotions(map);
  world.spatial = world::Spatial(map);
  world.zones = world::buildZones(map, world.motions);
  world.nav = world::buildNavGraph(map, world.motions);
  return world;
}

inline const world::World& smallWorld() {
  static const world::World world = makeSmallWorld();
  return world;
}

// Two cooperating players, Green (steady) and Blue, as the scenario's players.
inline Scenario twoPlayers(Mode mode = Mode::kCoop) {
  Scenario scenario;
  scenario.mode = mode;
  scenario.seed = 7;
  scenario.players = defaultPlayers({"green", "blue"});
  return scenario;
}

// The scenario's player specIndex, standing at `at` facing `angle`, with a player's start
// kit; its actor index.
inline int addPlayer(Game& game, size_t specIndex, glm::dvec2 at, double angle = 0) {
  const PlayerSpec& spec = game.scenario.players.at(specIndex);
  Actor actor;
  actor.role = Role::kPlayer;
  actor.player.spec = &spec;
  actor.name = spec.name;
  actor.pos = glm::dvec3(at, game.floorAt(at));
  actor.angle = angle;
  actor.player.inventory.ammoOf(Ammo::kBullets) = 50;
  actor.zone = game.zoneAt(at);
  Entity entity;
  entity.id = spec.id;
  entity.entityClass = "player";
  entity.initial = game.stateOf(actor);
  actor.entity = game.logger.addEntity(entity);
  game.actors.push_back(std::move(actor));
  return static_cast<int>(game.actors.size()) - 1;
}

// A monster of that kind ("imp"), asleep, at `at`; its actor index.
inline int addMonster(Game& game, std::string_view kindName, glm::dvec2 at, double angle = 0) {
  const world::ThingKind& kind = *world::thingKindNamed(kindName);
  Actor actor;
  actor.role = Role::kMonster;
  actor.monster.kind = &kind;
  actor.monster.kindName = std::string(kind.name);
  actor.monster.attack = &monsterAttack(kind.name);
  actor.name = actor.monster.kindName;
  actor.body = {static_cast<double>(kind.radius), static_cast<double>(kind.height), world::kMaxStep,
                true};
  actor.pos = glm::dvec3(at, game.floorAt(at));
  actor.angle = angle;
  actor.health = kind.health;
  actor.zone = game.zoneAt(at);
  Entity entity;
  entity.id = "m" + std::to_string(game.actors.size());
  entity.entityClass = "monster";
  entity.kind = actor.monster.kindName;
  entity.initial = game.stateOf(actor);
  actor.entity = game.logger.addEntity(entity);
  game.actors.push_back(std::move(actor));
  return static_cast<int>(game.actors.size()) - 1;
}

// How many events of that kind the session's ticks hold (the logger's finish() puts the
// last tic's there).
inline int eventsOfKind(const Session& session, std::string_view kind) {
  int count = 0;
  for (const Tick& tick : session.ticks) {
    for (const Event& event : tick.events) count += event.kind == kind;
  }
  return count;
}

}  // namespace gamecomic::sim::testing
