// Perception: who sees whom (range, field of view, line of sight from the eyes), and who
// hears a shot: monsters wake, deathmatch players come to look.
#pragma once

#include <glm/vec3.hpp>

#include "sim/actor.h"

namespace gamecomic::sim {

struct Game;

inline constexpr int kSightInterval = 5;  // tics between sight checks
inline constexpr double kSightRange = 2048;
inline constexpr double kHearingRange = 1400;  // deathmatch: how far a player hears gunfire

glm::dvec3 eye(const Actor& actor);
glm::dvec3 centre(const Actor& actor);

// Whether `from` sees `to` within that field of view (degrees; 360: all round).
bool canSee(const Game& game, const Actor& from, const Actor& to, double fieldOfView);
// How wide an actor looks for another: all round for monsters, ahead for players unless they
// hear the other.
double fieldOfView(const Game& game, const Actor& actor, const Actor& other);
bool enemies(const Game& game, const Actor& a, const Actor& b);

// Who sees whom now, logged as see events as sight begins and ends; idle monsters that see a
// player wake.
void updateSight(Game& game);
// A player fired: who hears it.
void noise(Game& game, const Actor& shooter, int shooterIndex);

}  // namespace gamecomic::sim
