// The monster: waking, attacking and chasing.
#include "sim/monster.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <string>

#include "sim/angles.h"
#include "sim/combat.h"
#include "sim/game.h"
#include "sim/movement.h"

namespace gamecomic::sim {
namespace {

// Claws or bites: a monster with a melee attack uses it on a target in reach.
void claw(Game& game, int monsterIndex, double heading) {
  Actor& actor = game.actors[monsterIndex];
  const MonsterAttack& attack = *actor.monster.attack;
  actor.angle = heading;
  game.logger.event("shoot", actor.entity, game.actors[actor.monster.target].entity).weapon =
      "claws";
  hurt(game, actor.monster.target, monsterIndex,
       attack.meleeUnit * static_cast<int>(game.rng.uniformInt(1, attack.meleeRolls)), "claws");
  actor.cooldown = attack.refire / 2 + static_cast<int>(game.rng.uniformInt(0, attack.refire / 2));
}

// A ranged attack: a projectile, or bullets that hit when they stray less than the target's
// half-width (widened, as monsters aim at the body, not its middle).
void shoot(Game& game, int monsterIndex, double heading, double distance) {
  Actor& actor = game.actors[monsterIndex];
  const MonsterAttack& attack = *actor.monster.attack;
  const int targetIndex = actor.monster.target;
  const Actor& target = game.actors[targetIndex];
  actor.angle = heading;
  actor.cooldown = attack.refire + static_cast<int>(game.rng.uniformInt(0, attack.refire));
  if (attack.projectileUnit > 0) {
    game.logger.event("shoot", actor.entity, target.entity).weapon = std::string(attack.projectile);
    launch(game, monsterIndex, targetIndex,
           {attack.projectileSpeed, attack.projectileUnit, attack.projectileRolls, 0,
            std::string(attack.projectile), std::string(attack.projectile)});
    return;
  }
  game.logger.event("shoot", actor.entity, target.entity).weapon = "bullets";
  int damage = 0;
  const double halfWidth = degrees(std::atan2(target.body.radius, std::max(distance, 1.0)));
  for (int p = 0; p < attack.hitscanPellets; ++p) {
    if (std::abs(game.rng.uniform(-22.5, 22.5)) < halfWidth * 2.5)
      damage += attack.hitscanUnit * static_cast<int>(game.rng.uniformInt(1, attack.hitscanRolls));
  }
  if (damage > 0) hurt(game, targetIndex, monsterIndex, damage, "bullets");
}

}  // namespace

void wake(Game& game, int monsterIndex, int targetIndex) {
  MonsterState& monster = game.actors[monsterIndex].monster;
  monster.awake = true;
  monster.target = targetIndex;
  game.actors[monsterIndex].cooldown = static_cast<int>(game.rng.uniformInt(10, 30));
}

void thinkMonster(Game& game, int monsterIndex) {
  Actor& monster = game.actors[monsterIndex];
  int& targetIndex = monster.monster.target;
  if (targetIndex < 0 || !game.actors[targetIndex].alive) {
    targetIndex = nearestPlayer(game, monster);
    if (targetIndex < 0) return;
  }
  const Actor& target = game.actors[targetIndex];
  const double distance = glm::distance(flat(monster.pos), flat(target.pos));
  const double heading = headingTo(flat(monster.pos), flat(target.pos));
  const MonsterAttack& attack = *monster.monster.attack;
  const bool sees = monster.seeing.count(targetIndex) > 0;
  if (monster.cooldown == 0 && sees) {
    const bool inReach = distance < monster.body.radius + target.body.radius + 48;
    if (inReach && attack.meleeUnit > 0) {
      claw(game, monsterIndex, heading);
      return;
    }
    // Ranged attacks come at random moments, more often close up.
    if ((attack.hitscanPellets > 0 || attack.projectileUnit > 0) &&
        game.rng.chance(distance < 600 ? 0.12 : 0.05)) {
      shoot(game, monsterIndex, heading, distance);
      return;
    }
  }
  chase(game, monster, heading);
}

int nearestPlayer(const Game& game, const Actor& monster) {
  int best = -1;
  double bestDistance = 2000;
  for (size_t j = 0; j < game.actors.size(); ++j) {
    if (game.actors[j].role != Role::kPlayer || !game.actors[j].alive) continue;
    const double distance = glm::distance(monster.pos, game.actors[j].pos);
    if (distance < bestDistance) {
      bestDistance = distance;
      best = static_cast<int>(j);
    }
  }
  return best;
}

void chase(Game& game, Actor& monster, double heading) {
  MonsterState& state = monster.monster;
  const double speed = state.kind->speed * 0.4 + 1;
  if (state.moveCount <= 0) {
    state.moveDir = std::round(heading / 45) * 45;
    state.moveCount = static_cast<int>(game.rng.uniformInt(8, 30));
  }
  --state.moveCount;
  static constexpr double kTurns[] = {0, 45, -45, 90, -90, 135, -135, 180};
  for (const double turn : kTurns) {
    const double direction = normalized(state.moveDir + turn);
    const glm::dvec2 delta(std::cos(radians(direction)) * speed,
                           std::sin(radians(direction)) * speed);
    const glm::dvec3 before = monster.pos;
    walk(game, monster, delta);
    if (glm::distance(before, monster.pos) > speed * 0.5) {
      state.moveDir = direction;
      turnToward(monster, direction, 20);
      return;
    }
    monster.pos = before;
    state.moveCount = 0;
  }
}

}  // namespace gamecomic::sim
