// The bot that plays each player: it fights what it sees, picks goals (items, prey, its
// partner, zones not yet seen), walks its path and comes back after dying.
#pragma once

#include <glm/vec3.hpp>

#include "sim/actor.h"
#include "sim/inventory.h"

namespace gamecomic::sim {

struct Game;

// One tic of a living player.
void thinkPlayer(Game& game, int playerIndex);
// A dead player comes back, at its start or a deathmatch start, with what a player starts
// with.
void respawn(Game& game, int playerIndex);

// Units a tic, by personality.
double moveSpeed(const Actor& actor);
// Whether the bot would go out of its way for the item.
bool wants(const Actor& actor, const Item& item);
// A path on the navigation graph to the goal; false (the route kept) when there is none.
bool planTo(Game& game, Actor& actor, glm::dvec3 goal);
// Picks what to do next and plans the way there.
void chooseGoal(Game& game, int playerIndex);
// A step along the route at that speed.
void followPath(Game& game, int playerIndex, double speed);

}  // namespace gamecomic::sim
