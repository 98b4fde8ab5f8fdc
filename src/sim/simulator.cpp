// The simulation loop: each tic doors and lifts move, the actors look, think and act,
// projectiles fly, items come back and lines are said; then the Logger records the tic.
#include "sim/simulator.h"

#include <cmath>

#include "sim/bot.h"
#include "sim/chatter.h"
#include "sim/combat.h"
#include "sim/game.h"
#include "sim/inventory.h"
#include "sim/monster.h"
#include "sim/movement.h"
#include "sim/mover.h"
#include "sim/perception.h"
#include "sim/placement.h"

namespace gamecomic::sim {
namespace {

class Simulation {
 public:
  Simulation(const Scenario& scenario, const world::World& world, const std::string& wadLabel)
      : game_(scenario, world) {
    Session& session = game_.result.session;
    session.source = "simulated";
    session.tickrate = kTicsPerSecond;
    session.date = scenario.date;
    session.world = {"doom", wadLabel, "", world.map.name, {}};
    for (const world::Zone& zone : world.zones.zones)
      session.zones.push_back({zone.id, zone.name, zone.outdoor, {}});
    placePlayers(game_);
    placeThings(game_);
    game_.movers = Movers(world, game_.spatial);
    scheduleTimedLines(game_);
  }

  SimulationResult run(const std::function<void(int, int)>& progress) {
    const int total = static_cast<int>(std::lround(game_.scenario.seconds * kTicsPerSecond));
    for (game_.tick = 1; game_.tick <= total; ++game_.tick) {
      game_.logger.beginTick(game_.tick);
      step();
      if (progress && game_.tick % 175 == 0) progress(game_.tick, total);
    }
    game_.logger.finish();
    if (progress) progress(total, total);
    return std::move(game_.result);
  }

 private:
  void step() {
    moveMovers(game_);
    settleOnFloors(game_);
    if (game_.tick % kSightInterval == 0) updateSight(game_);
    for (size_t i = 0; i < game_.actors.size(); ++i) {
      Actor& actor = game_.actors[i];
      if (actor.cooldown > 0) --actor.cooldown;
      if (!actor.alive) {
        if (actor.role == Role::kPlayer && actor.player.respawnAt == game_.tick)
          respawn(game_, static_cast<int>(i));
        continue;
      }
      if (actor.role == Role::kPlayer) {
        thinkPlayer(game_, static_cast<int>(i));
      } else if (actor.monster.awake) {
        thinkMonster(game_, static_cast<int>(i));
      }
    }
    moveProjectiles(game_);
    respawnItems(game_);
    updateShields(game_);
    sayLines(game_);
    for (Actor& actor : game_.actors) {
      trackZone(game_, actor);
      game_.logger.update(actor.entity, game_.stateOf(actor));
    }
  }

  Game game_;
};

}  // namespace

SimulationResult simulate(const Scenario& scenario, const world::World& world,
                          const std::string& wadLabel,
                          const std::function<void(int, int)>& progress) {
  return Simulation(scenario, world, wadLabel).run(progress);
}

}  // namespace gamecomic::sim
