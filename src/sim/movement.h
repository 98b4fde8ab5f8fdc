// How bodies move, players and monsters alike: walking against walls, steps and each other,
// standing on the floor under them, turning, and the zone they count as being in.
#pragma once

#include <glm/vec2.hpp>
#include <string>

#include "sim/actor.h"

namespace gamecomic::sim {

struct Game;

// Moves by delta where the map and the other bodies let it; a move that would end outside
// the map or in another body does not happen.
void walk(Game& game, Actor& actor, glm::dvec2 delta);
// Solid bodies do not pass through each other: true when moving to `to` would come closer to
// a living body it overlaps there.
bool bumpsInto(const Game& game, const Actor& actor, glm::dvec2 to);
// Turns toward a heading by at most maxTurn degrees.
void turnToward(Actor& actor, double heading, double maxTurn);
// Bodies stand on the highest floor under them: a lift carries them, a drop lets them fall.
void settleOnFloors(Game& game);
// Notes the zone an actor has entered, logged as an enter event.
void trackZone(Game& game, Actor& actor);
// The kind of passage between two zones ("door", "stairs", ...): "opening" from nowhere,
// "teleport" between zones no passage joins.
std::string passageKind(const world::World& world, int from, int to);

}  // namespace gamecomic::sim
