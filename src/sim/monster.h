// The monster: it wakes when it sees or hears a player, chases its target Doom style and
// attacks it, claws close up and bullets or projectiles at range, as the arsenal says.
#pragma once

#include "sim/actor.h"

namespace gamecomic::sim {

struct Game;

// The monster wakes with a target and a moment's delay before it attacks.
void wake(Game& game, int monsterIndex, int targetIndex);
// One tic of an awake monster.
void thinkMonster(Game& game, int monsterIndex);
// The nearest living player within 2000 units, -1 when there is none.
int nearestPlayer(const Game& game, const Actor& monster);
// Doom's chase: walk in one of eight directions toward the heading for a while; when
// blocked, try the others.
void chase(Game& game, Actor& monster, double heading);

}  // namespace gamecomic::sim
