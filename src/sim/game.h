// The state a simulation's parts share: scenario, map as it is now, actors, items,
// projectiles, movers, the random generator whose order of draws makes a session, the log.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "core/random.h"
#include "sim/actor.h"
#include "sim/chatter.h"
#include "sim/combat.h"
#include "sim/inventory.h"
#include "sim/logger.h"
#include "sim/mover.h"
#include "sim/scenario.h"
#include "sim/simulator.h"
#include "world/world.h"

namespace gamecomic::sim {

struct Game {
  Game(const Scenario& scenario, const world::World& world)
      : scenario(scenario),
        world(world),
        spatial(world.spatial),
        rng(scenario.seed),
        logger(result.session) {}
  Game(const Game&) = delete;  // the logger writes into this game's own session
  Game& operator=(const Game&) = delete;

  double floorAt(glm::dvec2 p) const { return spatial.floorAt(p).value_or(0); }
  int zoneAt(glm::dvec2 p) const { return world.zones.zoneAt(spatial, p); }
  // The player with that id, -1 when there is none.
  int actorOf(const std::string& id) const;
  // The nearest living team mate, -1 in a deathmatch or when there is none.
  int partnerOf(int playerIndex) const;
  // What the log says of an actor now.
  EntityState stateOf(const Actor& actor) const;
  // A key beat of a player's story (monsters have none). with: the other party's entity, or -1.
  void beat(int actorIndex, std::string kind, int with, std::string detail);

  const Scenario& scenario;
  const world::World& world;
  world::Spatial spatial;  // our own copy: doors and lifts move in it
  Rng rng;
  SimulationResult result;
  Logger logger;
  int tick = 0;
  std::vector<Actor> actors;  // players first, in the scenario's order, then monsters
  std::vector<Item> items;
  std::vector<Projectile> projectiles;
  Movers movers;
  std::vector<const world::Thing*> deathmatchStarts;
  std::vector<PendingLine> lines;  // lines to be said, in the order they were scheduled
  std::set<std::string> said;      // every line said or to be said: words are not said twice
  int nextProjectile = 1;          // the number in the next projectile's id
};

}  // namespace gamecomic::sim
