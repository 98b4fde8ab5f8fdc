// How bodies move: walking, bumping, turning, floors and zones.
#include "sim/movement.h"

#include <algorithm>
#include <glm/geometric.hpp>

#include "sim/angles.h"
#include "sim/game.h"

namespace gamecomic::sim {
namespace {

constexpr int kZoneSettleTics = 4;  // tics in a new zone before it counts

}  // namespace

void walk(Game& game, Actor& actor, glm::dvec2 delta) {
  const world::MoveResult moved = game.spatial.move(actor.pos, delta, actor.body);
  if (game.spatial.sectorAt(flat(moved.position)) == world::kNoIndex) return;
  if (bumpsInto(game, actor, flat(moved.position))) return;
  actor.pos = moved.position;
}

bool bumpsInto(const Game& game, const Actor& actor, glm::dvec2 to) {
  for (const Actor& other : game.actors) {
    if (&other == &actor || !other.alive) continue;
    const double reach = actor.body.radius + other.body.radius;
    const double now = glm::distance(flat(actor.pos), flat(other.pos));
    const double then = glm::distance(to, flat(other.pos));
    if (then < reach && then < now) return true;
  }
  return false;
}

void turnToward(Actor& actor, double heading, double maxTurn) {
  const double delta = angleDelta(actor.angle, heading);
  actor.angle = normalized(actor.angle + std::clamp(delta, -maxTurn, maxTurn));
}

void settleOnFloors(Game& game) {
  for (Actor& actor : game.actors) {
    if (actor.alive) actor.pos.z = game.spatial.spanUnder(flat(actor.pos), actor.body.radius).floor;
  }
}

void trackZone(Game& game, Actor& actor) {
  if (!actor.alive) return;
  const int zone = game.zoneAt(flat(actor.pos));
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
  if (++actor.zoneCandidateTics < kZoneSettleTics) return;
  Event& enter = game.logger.event("enter", actor.entity);
  enter.zone = zone;
  enter.from = actor.zone;
  enter.via = passageKind(game.world, actor.zone, zone);
  actor.zone = zone;
  actor.zoneCandidateTics = 0;
  if (actor.role == Role::kPlayer) {
    Route& route = actor.player.route;
    route.visitedZones.insert(zone);
    if (route.goalZone == zone) route.replanAt = game.tick;
  }
}

std::string passageKind(const world::World& world, int from, int to) {
  if (from < 0) return "opening";
  const int a = std::min(from, to), b = std::max(from, to);
  for (const world::Passage& passage : world.zones.passages) {
    if (passage.zoneA == a && passage.zoneB == b) return world::passageKindName(passage.kind);
  }
  return "teleport";
}

}  // namespace gamecomic::sim
