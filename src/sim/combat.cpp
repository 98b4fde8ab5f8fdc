// Combat: shots, projectiles, wounds and deaths.
#include "sim/combat.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "sim/angles.h"
#include "sim/chatter.h"
#include "sim/game.h"
#include "sim/perception.h"

namespace gamecomic::sim {
namespace {

constexpr int kProjectileLifeTics = 10 * kTicsPerSecond;

void explode(Game& game, const Projectile& projectile, int spared) {
  auto& actors = game.actors;
  for (size_t j = 0; j < actors.size(); ++j) {
    if (static_cast<int>(j) == spared || !actors[j].alive) continue;
    const double distance =
        glm::distance(projectile.pos, centre(actors[j])) - actors[j].body.radius;
    if (distance < projectile.splash &&
        game.spatial.lineOfSight(projectile.pos, centre(actors[j]))) {
      hurt(game, static_cast<int>(j), projectile.owner,
           static_cast<int>(projectile.splash - std::max(0.0, distance)), projectile.weapon);
    }
  }
}

EntityState currentState(const Game& game, const Projectile& projectile) {
  EntityState state = game.result.session.entities[projectile.entity].initial;
  state.x = projectile.pos.x;
  state.y = projectile.pos.y;
  state.z = projectile.pos.z;
  state.angle = headingTo({0, 0}, flat(projectile.velocity));
  return state;
}

}  // namespace

int absorb(Actor& victim, int damage, int tick) {
  if (victim.invulnerable && victim.shieldUntil > tick) damage = 0;
  if (victim.armor > 0 && damage > 0) {
    const int absorbed = std::min(victim.armor, static_cast<int>(damage * victim.armorFactor));
    victim.armor -= absorbed;
    damage -= absorbed;
  }
  return damage;
}

void fire(Game& game, int shooterIndex, int targetIndex) {
  Actor& actor = game.actors[shooterIndex];
  PlayerState& player = actor.player;
  const Weapon& weapon = *player.inventory.weapon;
  Actor& target = game.actors[targetIndex];
  const double distance = glm::distance(flat(actor.pos), flat(target.pos));
  if (weapon.melee && distance > weapon.range + target.body.radius) return;
  if (weapon.ammo != Ammo::kNone) player.inventory.ammoOf(weapon.ammo) -= weapon.ammoPerShot;
  actor.cooldown = weapon.refire;
  player.lastFiredTick = game.tick;
  Event& shot = game.logger.event("shoot", actor.entity, target.entity);
  shot.weapon = std::string(weapon.name);
  noise(game, actor, shooterIndex);
  if (weapon.projectileSpeed > 0) {
    launch(game, shooterIndex, targetIndex,
           {weapon.projectileSpeed, weapon.damageUnit, weapon.damageRolls, weapon.splashRadius,
            std::string(weapon.projectile), std::string(weapon.name)});
    return;
  }
  // Each pellet strays by the weapon's spread and the bot's aim; it hits when it strays less
  // than the target's half-width seen from here.
  const double aimError = (1.0 - player.spec->skill) * 4.0 + 0.5;
  const double halfWidth = degrees(std::atan2(target.body.radius, std::max(distance, 1.0)));
  int damage = 0;
  for (int p = 0; p < weapon.pellets; ++p) {
    const double stray =
        game.rng.uniform(-1, 1) * weapon.spreadDegrees + game.rng.uniform(-1, 1) * aimError;
    if (weapon.melee || std::abs(stray) < halfWidth) {
      damage += weapon.damageUnit * static_cast<int>(game.rng.uniformInt(1, weapon.damageRolls));
    }
  }
  if (damage > 0) hurt(game, targetIndex, shooterIndex, damage, std::string(weapon.name));
}

void hurt(Game& game, int victimIndex, int attackerIndex, int damage, const std::string& weapon) {
  Actor& victim = game.actors[victimIndex];
  if (!victim.alive) return;
  damage = absorb(victim, damage, game.tick);
  Actor& attacker = game.actors[attackerIndex];
  if (attacker.role == Role::kPlayer && attacker.player.fighting == victimIndex)
    attacker.player.lastHitTick = game.tick;
  Event& hit = game.logger.event("hit", attacker.entity, victim.entity);
  hit.damage = damage;
  if (!weapon.empty()) hit.weapon = weapon;
  victim.health -= damage;
  if (victim.role == Role::kMonster && attackerIndex != victimIndex &&
      (!victim.monster.awake || game.rng.chance(0.3)) && attacker.alive) {
    victim.monster.awake = true;
    victim.monster.target = attackerIndex;
  }
  if (victim.health <= 0) die(game, victimIndex, attackerIndex, weapon);
}

void die(Game& game, int victimIndex, int killerIndex, const std::string& weapon) {
  Actor& victim = game.actors[victimIndex];
  Actor& killer = game.actors[killerIndex];
  victim.alive = false;
  victim.player.route.path.clear();
  Event& kill = game.logger.event("kill", killer.entity, victim.entity);
  if (!weapon.empty()) kill.weapon = weapon;
  game.logger.event("die", victim.entity, killer.entity);
  for (int j : victim.seeing)
    game.logger.event("see", victim.entity, game.actors[j].entity).on = false;
  victim.seeing.clear();
  for (Actor& other : game.actors) {
    if (other.seeing.erase(victimIndex))
      game.logger.event("see", other.entity, victim.entity).on = false;
    if (other.role == Role::kMonster && other.monster.target == victimIndex)
      other.monster.target = -1;
  }
  const auto nameOf = [](const Actor& actor) {
    return actor.role == Role::kPlayer ? actor.name : actor.monster.kindName;
  };
  if (victim.role == Role::kPlayer) {
    victim.player.respawnAt = game.tick + kRespawnTics;
    game.beat(victimIndex, "death", killer.entity, nameOf(killer));
    const int partner = game.partnerOf(victimIndex);
    if (partner >= 0) talk(game, partner, victimIndex, Situation::kPartnerDown, "");
  }
  if (killer.role == Role::kPlayer && killerIndex != victimIndex) {
    game.beat(killerIndex, "kill", victim.entity, nameOf(victim));
    if (victim.role == Role::kPlayer) {
      talk(game, killerIndex, victimIndex, Situation::kFragged, "");
    } else if (game.rng.chance(0.35)) {
      talk(game, killerIndex, game.partnerOf(killerIndex), Situation::kTaunt,
           victim.monster.kindName);
    }
  }
}

void launch(Game& game, int ownerIndex, int targetIndex, const Missile& missile) {
  const Actor& owner = game.actors[ownerIndex];
  const Actor& target = game.actors[targetIndex];
  Projectile projectile;
  projectile.owner = ownerIndex;
  projectile.pos = owner.pos + glm::dvec3(0, 0, owner.body.height * 0.6);
  const glm::dvec3 aim =
      centre(target) + glm::dvec3(game.rng.uniform(-16, 16), game.rng.uniform(-16, 16), 0);
  projectile.velocity = glm::normalize(aim - projectile.pos) * missile.speed;
  projectile.damageUnit = missile.damageUnit;
  projectile.damageRolls = missile.damageRolls;
  projectile.splash = missile.splash;
  projectile.weapon = missile.weapon;
  Entity entity;
  entity.id = fmt::format("p{}", game.nextProjectile++);
  entity.entityClass = "projectile";
  entity.kind = missile.kind;
  entity.initial.x = std::round(projectile.pos.x * 10) / 10;
  entity.initial.y = std::round(projectile.pos.y * 10) / 10;
  entity.initial.z = std::round(projectile.pos.z * 10) / 10;
  entity.initial.angle = normalized(std::round(headingTo(flat(projectile.pos), flat(aim))));
  entity.initial.zone = owner.zone;
  projectile.entity = game.logger.spawn(game.tick, entity);
  game.projectiles.push_back(projectile);
}

void moveProjectiles(Game& game) {
  for (Projectile& projectile : game.projectiles) {
    if (!projectile.alive) continue;
    const glm::dvec3 next = projectile.pos + projectile.velocity;
    int victim = -1;
    for (size_t j = 0; j < game.actors.size(); ++j) {
      const Actor& actor = game.actors[j];
      if (!actor.alive || static_cast<int>(j) == projectile.owner) continue;
      if (glm::distance(flat(next), flat(actor.pos)) < actor.body.radius + 8 &&
          next.z >= actor.pos.z - 8 && next.z <= actor.pos.z + actor.body.height + 8) {
        victim = static_cast<int>(j);
        break;
      }
    }
    const bool wall = victim < 0 && (!game.spatial.lineOfSight(projectile.pos, next) ||
                                     game.spatial.sectorAt(flat(next)) == world::kNoIndex);
    const bool tooLong =
        game.tick - game.result.session.entities[projectile.entity].spawnTick > kProjectileLifeTics;
    if (victim >= 0 || wall || tooLong) {
      projectile.alive = false;
      if (victim >= 0) {
        hurt(game, victim, projectile.owner,
             projectile.damageUnit *
                 static_cast<int>(game.rng.uniformInt(1, projectile.damageRolls)),
             projectile.weapon);
      }
      if (projectile.splash > 0) explode(game, projectile, victim);
      EntityState gone = currentState(game, projectile);
      gone.present = false;
      game.logger.update(projectile.entity, gone);
      continue;
    }
    projectile.pos = next;
    game.logger.update(projectile.entity, currentState(game, projectile));
  }
  std::erase_if(game.projectiles, [](const Projectile& p) { return !p.alive; });
}

}  // namespace gamecomic::sim
