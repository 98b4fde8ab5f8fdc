// Perception: sight checks and their see events, and the noise of a shot.
#include "sim/perception.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <set>

#include "sim/angles.h"
#include "sim/chatter.h"
#include "sim/game.h"
#include "sim/monster.h"

namespace gamecomic::sim {

glm::dvec3 eye(const Actor& actor) {
  return actor.pos +
         glm::dvec3(
             0, 0, actor.role == Role::kPlayer ? world::kPlayerEyeHeight : actor.body.height * 0.7);
}

glm::dvec3 centre(const Actor& actor) {
  return actor.pos + glm::dvec3(0, 0, actor.body.height * 0.5);
}

bool canSee(const Game& game, const Actor& from, const Actor& to, double fieldOfView) {
  const double distance = glm::distance(flat(from.pos), flat(to.pos));
  if (distance > kSightRange) return false;
  if (fieldOfView < 360 && distance > 64 &&
      std::abs(angleDelta(from.angle, headingTo(flat(from.pos), flat(to.pos)))) > fieldOfView / 2) {
    return false;
  }
  return game.spatial.lineOfSight(eye(from), centre(to));
}

// Monsters that are awake know where their target is; players look ahead, and hear another
// player close by, or one whose shots they just heard.
double fieldOfView(const Game& game, const Actor& actor, const Actor& other) {
  if (actor.role == Role::kMonster) return 360;
  if (other.role == Role::kPlayer && game.scenario.mode == Mode::kDeathmatch) {
    const bool heard = actor.player.heard >= 0 && &game.actors[actor.player.heard] == &other &&
                       game.tick - actor.player.heardTick < kTicsPerSecond;
    if (heard || glm::distance(flat(actor.pos), flat(other.pos)) < 256) return 360;
  }
  return 120;
}

bool enemies(const Game& game, const Actor& a, const Actor& b) {
  if (a.role != b.role) return true;
  return a.role == Role::kPlayer && game.scenario.mode == Mode::kDeathmatch;
}

void updateSight(Game& game) {
  auto& actors = game.actors;
  for (size_t i = 0; i < actors.size(); ++i) {
    Actor& actor = actors[i];
    std::set<int> now;
    if (actor.alive && (actor.role == Role::kPlayer || actor.monster.awake)) {
      for (size_t j = 0; j < actors.size(); ++j) {
        const Actor& other = actors[j];
        if (i == j || !other.alive) continue;
        if (actor.role == Role::kMonster && static_cast<int>(j) != actor.monster.target) continue;
        if (actor.role == Role::kPlayer && other.role == Role::kMonster && !other.monster.awake &&
            glm::distance(flat(actor.pos), flat(other.pos)) > 1200) {
          continue;
        }
        if (canSee(game, actor, other, fieldOfView(game, actor, other)))
          now.insert(static_cast<int>(j));
      }
    }
    for (int j : now) {
      if (!actor.seeing.count(j)) {
        game.logger.event("see", actor.entity, actors[j].entity).on = true;
        if (actor.role == Role::kPlayer) noticed(game, static_cast<int>(i), j);
      }
    }
    for (int j : actor.seeing) {
      if (!now.count(j)) game.logger.event("see", actor.entity, actors[j].entity).on = false;
    }
    actor.seeing = std::move(now);
  }
  // Idle monsters look for players (ambushers only by sight, in front of them), half of them
  // at each check.
  for (size_t i = 0; i < actors.size(); ++i) {
    Actor& monster = actors[i];
    if (monster.role != Role::kMonster || !monster.alive || monster.monster.awake) continue;
    if ((game.tick / kSightInterval + static_cast<int>(i)) % 2) continue;
    for (size_t j = 0; j < actors.size(); ++j) {
      const Actor& player = actors[j];
      if (player.role != Role::kPlayer || !player.alive) continue;
      if (glm::distance(flat(monster.pos), flat(player.pos)) > monster.monster.attack->wakeDistance)
        continue;
      if (canSee(game, monster, player, monster.monster.ambush ? 180 : 360)) {
        wake(game, static_cast<int>(i), static_cast<int>(j));
        break;
      }
    }
  }
}

// Monsters that hear it wake, as Doom's sound propagation does, roughly; in a deathmatch the
// other players hear it too and come to see.
void noise(Game& game, const Actor& shooter, int shooterIndex) {
  auto& actors = game.actors;
  if (game.scenario.mode == Mode::kDeathmatch) {
    for (size_t i = 0; i < actors.size(); ++i) {
      Actor& player = actors[i];
      if (player.role != Role::kPlayer || !player.alive || static_cast<int>(i) == shooterIndex)
        continue;
      if (glm::distance(flat(player.pos), flat(shooter.pos)) > kHearingRange) continue;
      PlayerState& hearer = player.player;
      if (hearer.heard != shooterIndex || game.tick - hearer.heardTick > 2 * kTicsPerSecond) {
        // Soon, not all on one tick.
        hearer.route.replanAt = std::min(hearer.route.replanAt, game.tick + 5);
      }
      hearer.heard = shooterIndex;
      hearer.heardTick = game.tick;
    }
  }
  for (size_t i = 0; i < actors.size(); ++i) {
    Actor& monster = actors[i];
    if (monster.role != Role::kMonster || !monster.alive || monster.monster.awake ||
        monster.monster.ambush)
      continue;
    // Doom's sound floods through open sectors; ours reaches the shooter's zone and whoever
    // stands in sight close by, so a map's monsters are met as the players explore it.
    const double distance = glm::distance(flat(monster.pos), flat(shooter.pos));
    if (distance > 1000) continue;
    if (monster.zone == shooter.zone ||
        (distance < 600 && game.spatial.lineOfSight(eye(monster), eye(shooter)))) {
      wake(game, static_cast<int>(i), shooterIndex);
    }
  }
}

}  // namespace gamecomic::sim
