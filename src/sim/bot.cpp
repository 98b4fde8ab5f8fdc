// The bot: fighting, goals, paths and respawning.
#include "sim/bot.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <utility>
#include <vector>

#include "sim/angles.h"
#include "sim/chatter.h"
#include "sim/combat.h"
#include "sim/game.h"
#include "sim/movement.h"
#include "sim/mover.h"
#include "sim/perception.h"

namespace gamecomic::sim {
namespace {

int closestVisibleEnemy(const Game& game, int index) {
  const Actor& actor = game.actors[index];
  int best = -1;
  double bestDistance = 1e18;
  for (int j : actor.seeing) {
    const Actor& other = game.actors[j];
    if (!other.alive || !enemies(game, actor, other)) continue;
    const double distance = glm::distance(actor.pos, other.pos);
    if (distance < bestDistance) {
      bestDistance = distance;
      best = j;
    }
  }
  return best;
}

// A bot fights what it can hurt: with only its fists it leaves far enemies alone, and it
// gives up on an enemy it has not hit for a while (out of reach on a ledge, say).
bool worthFighting(Game& game, int index, int enemyIndex) {
  Actor& actor = game.actors[index];
  PlayerState& player = actor.player;
  if (game.tick < player.ignoreUntil[enemyIndex]) return false;
  const double distance = glm::distance(actor.pos, game.actors[enemyIndex].pos);
  chooseWeapon(player.inventory, distance);
  const double reach = player.spec->personality == Personality::kReckless ? 400 : 160;
  if (player.inventory.weapon->melee && distance > reach) return false;
  if (player.fighting != enemyIndex) {
    player.fighting = enemyIndex;
    player.fightSince = game.tick;
    player.lastHitTick = game.tick;
  }
  if (game.tick - player.lastHitTick > 8 * kTicsPerSecond) {
    player.ignoreUntil[enemyIndex] = game.tick + 12 * kTicsPerSecond;
    player.fighting = -1;
    return false;
  }
  return true;
}

void fight(Game& game, int index, int enemyIndex) {
  Actor& actor = game.actors[index];
  const Actor& enemy = game.actors[enemyIndex];
  const PlayerSpec& spec = *actor.player.spec;
  chooseWeapon(actor.player.inventory, glm::distance(actor.pos, enemy.pos));
  const double heading = headingTo(flat(actor.pos), flat(enemy.pos));
  turnToward(actor, heading, 8 + 10 * spec.skill);
  const double distance = glm::distance(flat(actor.pos), flat(enemy.pos));
  // Keep a distance that suits the personality, strafing now and then.
  double want = 320;
  if (spec.personality == Personality::kReckless)
    want = actor.player.inventory.weapon->melee ? 40 : 160;
  if (spec.personality == Personality::kCautious) want = 480;
  glm::dvec2 direction(std::cos(radians(heading)), std::sin(radians(heading)));
  glm::dvec2 move(0, 0);
  if (distance > want + 64) move += direction;
  if (distance < want - 64) move -= direction;
  if ((game.tick / 40 + index) % 2)
    move += glm::dvec2(-direction.y, direction.x) * 0.6;
  else
    move -= glm::dvec2(-direction.y, direction.x) * 0.6;
  if (glm::length(move) > 0) walk(game, actor, glm::normalize(move) * (moveSpeed(actor) * 0.7));
  if (actor.cooldown == 0 && std::abs(angleDelta(actor.angle, heading)) < 12)
    fire(game, index, enemyIndex);
}

// Deathmatch: go where shots were heard, or after the nearest other player now and then.
// armed: only when the bot feels ready for a fight (a good weapon, or plenty of health);
// otherwise it first gets what it needs.
bool hunt(Game& game, int index, bool armed) {
  Actor& actor = game.actors[index];
  PlayerState& player = actor.player;
  const bool ready = player.inventory.weapon->rank >= 4 || actor.health >= 80;  // a shotgun+
  if (armed && (!ready || actor.health < 40)) return false;
  if (player.heard >= 0 && game.tick - player.heardTick < 3 * kTicsPerSecond &&
      game.actors[player.heard].alive && planTo(game, actor, game.actors[player.heard].pos)) {
    player.route.replanAt = game.tick + kTicsPerSecond;
    return true;
  }
  const double eagerness = player.spec->personality == Personality::kCautious ? 0.4 : 0.75;
  if (!game.rng.chance(armed ? eagerness : eagerness / 2)) return false;
  int prey = -1;
  double nearest = 1e18;
  for (size_t j = 0; j < game.actors.size(); ++j) {
    if (static_cast<int>(j) == index || game.actors[j].role != Role::kPlayer ||
        !game.actors[j].alive)
      continue;
    const double distance = glm::distance(actor.pos, game.actors[j].pos);
    if (distance < nearest) {
      nearest = distance;
      prey = static_cast<int>(j);
    }
  }
  if (prey < 0 || !planTo(game, actor, game.actors[prey].pos)) return false;
  player.route.replanAt = game.tick + 2 * kTicsPerSecond;  // the prey moves
  return true;
}

// The link of the nav edge between two consecutive path nodes.
const world::NavEdge* edgeBetween(const world::NavGraph& nav, int from, int to) {
  for (uint32_t e = nav.firstEdge[from]; e < nav.firstEdge[from + 1]; ++e) {
    if (nav.edges[e].to == to) return &nav.edges[e];
  }
  return nullptr;
}

// No path anywhere (a start the navigation graph does not reach, say): walk ahead and turn
// away from walls until the graph takes over again.
void roam(Game& game, Actor& actor, double speed) {
  const glm::dvec3 before = actor.pos;
  const double heading = radians(actor.angle);
  walk(game, actor, glm::dvec2(std::cos(heading), std::sin(heading)) * speed * 0.6);
  if (glm::distance(before, actor.pos) < 0.5) {
    actor.angle =
        normalized(actor.angle + (game.rng.chance(0.5) ? 1 : -1) * game.rng.uniform(45, 135));
  }
}

}  // namespace

void thinkPlayer(Game& game, int playerIndex) {
  if (playerIndex == 0 && game.tick >= kTicsPerSecond) meetings(game);
  Actor& actor = game.actors[playerIndex];
  Route& route = actor.player.route;
  const int enemy = closestVisibleEnemy(game, playerIndex);
  pickUpItems(game, playerIndex);
  if (enemy >= 0 && worthFighting(game, playerIndex, enemy)) {
    fight(game, playerIndex, enemy);
    return;
  }
  if (actor.health < 35 && actor.player.spec->personality != Personality::kReckless &&
      game.tick >= actor.player.talkAfter) {
    const int partner = game.partnerOf(playerIndex);
    if (partner >= 0 && game.rng.chance(0.01))
      talk(game, playerIndex, partner, Situation::kHurt, "");
  }
  if (route.step >= route.path.size() && route.goalItem >= 0) {
    // At the end of the path and still not in reach.
    route.unreachableItems.insert(route.goalItem);
    route.goalItem = -1;
  }
  if (route.step >= route.path.size() && route.goalZone >= 0) {
    route.visitedZones.insert(route.goalZone);  // reached its middle, whichever zone that lies in
    route.goalZone = -1;
  }
  if (game.tick >= route.replanAt || route.step >= route.path.size()) chooseGoal(game, playerIndex);
  followPath(game, playerIndex, moveSpeed(actor));
}

void respawn(Game& game, int playerIndex) {
  Actor& actor = game.actors[playerIndex];
  actor.alive = true;
  actor.health = 100;
  actor.armor = 0;
  actor.armorFactor = 0;
  Inventory& inventory = actor.player.inventory;
  inventory.weapons = {"fist", "pistol"};
  inventory.ammo = {};
  inventory.ammoOf(Ammo::kBullets) = 50;
  inventory.weapon = &pistol();
  actor.shieldUntil = 0;
  actor.invulnerable = false;
  actor.player.route.path.clear();
  actor.player.route.goalItem = actor.player.route.goalZone = -1;
  const auto& starts = game.deathmatchStarts;
  if (game.scenario.mode == Mode::kDeathmatch && !starts.empty()) {
    const world::Thing& start = *starts[static_cast<size_t>(
        game.rng.uniformInt(0, static_cast<int64_t>(starts.size()) - 1))];
    actor.pos = glm::dvec3(start.x, start.y, game.floorAt({start.x, start.y}));
    actor.angle = normalized(start.angle);
  } else {
    actor.pos = actor.player.start;
    actor.angle = actor.player.startAngle;
  }
  actor.zone = game.zoneAt(flat(actor.pos));
  game.logger.event("spawn", actor.entity);
}

double moveSpeed(const Actor& actor) {
  switch (actor.player.spec->personality) {
    case Personality::kCautious:
      return 8;
    case Personality::kSteady:
      return 9.5;
    case Personality::kReckless:
      return 11;
  }
  return 9;
}

bool wants(const Actor& actor, const Item& item) {
  const Pickup& pickup = *item.pickup;
  const Inventory& inventory = actor.player.inventory;
  if (pickup.weapon) return !inventory.weapons.count(pickup.weapon->name);
  if (pickup.health > 0)
    return actor.health <
           std::min(pickup.healthLimit,
                    actor.player.spec->personality == Personality::kCautious ? 80 : 60);
  if (pickup.armor > 0) return actor.armor < 50;
  if (pickup.shieldSeconds > 0) return true;
  if (pickup.ammo != Ammo::kNone) return inventory.ammoOf(pickup.ammo) < 20;
  return pickup.key;
}

bool planTo(Game& game, Actor& actor, glm::dvec3 goal) {
  const world::NavGraph& nav = game.world.nav;
  const int from = nav.nearestNode(game.spatial, actor.pos);
  const int to = nav.nearestNode(game.spatial, goal);
  if (from == world::kNoIndex || to == world::kNoIndex) return false;
  std::vector<int> path = nav.path(from, to);
  if (path.size() < 2) return false;  // unreachable, or already there
  Route& route = actor.player.route;
  for (const int node : path) {
    if (route.badNodes.count(node)) return false;  // it got stuck there before
  }
  route.path = std::move(path);
  route.step = 0;
  route.closest = 1e18;
  route.closerSince = game.tick;
  route.lastGoalDistance = 1e18;
  return true;
}

void chooseGoal(Game& game, int playerIndex) {
  Actor& actor = game.actors[playerIndex];
  Route& route = actor.player.route;
  route.replanAt = game.tick + 4 * kTicsPerSecond;
  route.goalItem = -1;
  const bool deathmatch = game.scenario.mode == Mode::kDeathmatch;
  if (deathmatch && hunt(game, playerIndex, /*armed=*/true)) return;
  // Something worth picking up not too far away.
  std::vector<std::pair<double, const Item*>> wanted;
  for (const Item& item : game.items) {
    if (!item.present || !wants(actor, item) || route.unreachableItems.count(item.entity)) continue;
    const double distance = glm::distance(flat(actor.pos), flat(item.pos));
    if (distance < 1500) wanted.emplace_back(distance, &item);
  }
  std::sort(wanted.begin(), wanted.end(), [](auto& a, auto& b) { return a.first < b.first; });
  for (size_t k = 0; k < std::min<size_t>(wanted.size(), 3); ++k) {
    if (planTo(game, actor, wanted[k].second->pos)) {
      route.goalItem = wanted[k].second->entity;
      return;
    }
    route.unreachableItems.insert(wanted[k].second->entity);
  }
  if (deathmatch && hunt(game, playerIndex, /*armed=*/false)) return;
  // In a team, stay within reach of the partner.
  const int partner = game.partnerOf(playerIndex);
  if (partner >= 0 && glm::distance(actor.pos, game.actors[partner].pos) > 600 &&
      actor.player.spec->personality != Personality::kReckless &&
      planTo(game, actor, game.actors[partner].pos)) {
    return;
  }
  // Explore: the nearest zone not yet visited, else any zone.
  const auto& zones = game.world.zones.zones;
  std::vector<std::pair<double, int>> candidates;
  for (size_t z = 0; z < zones.size(); ++z) {
    if (route.unreachableZones.count(static_cast<int>(z))) continue;
    const double distance = glm::distance(flat(actor.pos), zones[z].centre);
    const bool fresh = !route.visitedZones.count(static_cast<int>(z));
    candidates.emplace_back(distance + (fresh ? 0 : 1e6) + game.rng.uniform(0, 200),
                            static_cast<int>(z));
  }
  std::sort(candidates.begin(), candidates.end());
  for (size_t k = 0; k < std::min<size_t>(candidates.size(), 4); ++k) {
    const world::Zone& zone = zones[candidates[k].second];
    // The zone's centre may lie in a wall; aim at its nearest walkable point.
    const glm::dvec2 c = zone.centre;
    if (planTo(game, actor, glm::dvec3(c, game.floorAt(c)))) {
      route.goalZone = candidates[k].second;
      return;
    }
    route.unreachableZones.insert(candidates[k].second);
  }
  // Nothing in particular: wander to some walkable spot.
  const auto& nodes = game.world.nav.nodes;
  for (int attempt = 0; attempt < 6 && !nodes.empty(); ++attempt) {
    const auto& node =
        nodes[static_cast<size_t>(game.rng.uniformInt(0, static_cast<int64_t>(nodes.size()) - 1))];
    if (glm::distance(flat(node.position), flat(actor.pos)) < 2000 &&
        planTo(game, actor, node.position))
      return;
  }
  route.path.clear();
  // What was out of reach may be reachable later (a door opened, a lift came down).
  if (game.tick % (30 * kTicsPerSecond) < 5) {
    route.unreachableItems.clear();
    route.unreachableZones.clear();
    route.badNodes.clear();
  }
}

void followPath(Game& game, int playerIndex, double speed) {
  Actor& actor = game.actors[playerIndex];
  Route& route = actor.player.route;
  if (route.step >= route.path.size()) {
    roam(game, actor, speed);
    return;
  }
  const world::NavGraph& nav = game.world.nav;
  const auto& nodes = nav.nodes;
  // Skip nodes already reached; a teleporter's node takes the walker to its destination.
  while (route.step < route.path.size() &&
         glm::distance(flat(actor.pos), flat(nodes[route.path[route.step]].position)) < 20) {
    if (route.step + 1 < route.path.size()) {
      const world::NavEdge* edge =
          edgeBetween(nav, route.path[route.step], route.path[route.step + 1]);
      if (edge && edge->link == world::NavLink::kTeleport) {
        const glm::dvec3 destination = nodes[route.path[route.step + 1]].position;
        if (bumpsInto(game, actor, flat(destination))) break;  // someone stands on it: wait
        actor.pos = glm::dvec3(flat(destination), game.floorAt(flat(destination)));
        ++route.step;
      }
    }
    ++route.step;
    route.closest = 1e18;
    route.closerSince = game.tick;
  }
  if (route.step >= route.path.size()) {
    roam(game, actor, speed);
    return;
  }
  // Open doors and call lifts on the way.
  for (size_t k = route.step; k + 1 < route.path.size() && k < route.step + 4; ++k) {
    const world::NavEdge* edge = edgeBetween(nav, route.path[k], route.path[k + 1]);
    if (edge && (edge->link == world::NavLink::kDoor || edge->link == world::NavLink::kLift)) {
      startMover(game, edge->sector, playerIndex);
    }
  }
  const glm::dvec2 next = flat(nodes[route.path[route.step]].position);
  const glm::dvec2 delta = next - flat(actor.pos);
  const double distance = glm::length(delta);
  const double heading = headingTo(flat(actor.pos), next);
  turnToward(actor, heading, 15);
  const glm::dvec3 before = actor.pos;
  walk(game, actor, delta / std::max(distance, 1e-9) * std::min(speed, distance));
  if (glm::distance(before, actor.pos) < 0.5) {
    // Caught on a corner or another body: sidestep, as a player would.
    const double side = radians(heading + ((game.tick / 12) % 2 ? 90 : -90));
    walk(game, actor, glm::dvec2(std::cos(side), std::sin(side)) * speed * 0.5);
  }
  // No headway toward the next node for two seconds: that way is blocked (a closed door, a
  // lift that is up, a ledge); find another goal.
  if (distance < route.closest - 8) {
    route.closest = distance;
    route.closerSince = game.tick;
  } else if (game.tick - route.closerSince > 2 * kTicsPerSecond) {
    route.badNodes.insert(route.path[route.step]);
    if (route.goalItem >= 0) route.unreachableItems.insert(route.goalItem);
    if (route.goalZone >= 0) route.unreachableZones.insert(route.goalZone);
    route.replanAt = game.tick;
    route.closest = 1e18;
    route.closerSince = game.tick;
  }
}

}  // namespace gamecomic::sim
