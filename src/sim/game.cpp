// What the parts of a simulation ask of the shared state: players by id, partners, the
// logged state of an actor, key beats.
#include "sim/game.h"

#include <glm/geometric.hpp>

namespace gamecomic::sim {

int Game::actorOf(const std::string& id) const {
  for (size_t i = 0; i < actors.size(); ++i) {
    if (actors[i].role == Role::kPlayer && actors[i].player.spec->id == id)
      return static_cast<int>(i);
  }
  return -1;
}

int Game::partnerOf(int playerIndex) const {
  if (scenario.mode == Mode::kDeathmatch) return -1;
  int best = -1;
  double bestDistance = 1e18;
  for (size_t j = 0; j < actors.size(); ++j) {
    if (static_cast<int>(j) == playerIndex || actors[j].role != Role::kPlayer || !actors[j].alive)
      continue;
    const double distance = glm::distance(actors[playerIndex].pos, actors[j].pos);
    if (distance < bestDistance) {
      bestDistance = distance;
      best = static_cast<int>(j);
    }
  }
  return best;
}

EntityState Game::stateOf(const Actor& actor) const {
  EntityState state;
  state.present = true;
  state.x = actor.pos.x;
  state.y = actor.pos.y;
  state.z = actor.pos.z;
  state.angle = actor.angle;
  state.health = actor.health;
  state.armor = actor.armor;
  state.weapon = actor.role == Role::kPlayer ? std::string(actor.player.inventory.weapon->name)
                                             : std::string();
  state.zone = actor.zone;
  state.shielded = actor.shieldUntil > tick;
  return state;
}

void Game::beat(int actorIndex, std::string kind, int with, std::string detail) {
  const Actor& actor = actors[actorIndex];
  if (actor.role != Role::kPlayer) return;
  const auto& entities = result.session.entities;
  result.truth.push_back({tick, actor.player.spec->id, std::move(kind),
                          with >= 0 ? entities[static_cast<size_t>(with)].id : std::string(),
                          std::move(detail)});
}

}  // namespace gamecomic::sim
