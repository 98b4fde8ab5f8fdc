// Setting up a game: the players on the map's starts (deathmatch starts in a deathmatch), the
// map's monsters and pickups for the scenario's skill, and the scenario's own items.
#pragma once

namespace gamecomic::sim {

struct Game;

void placePlayers(Game& game);
// Monsters (unless the scenario has none) and items; a scenario item off the map is an
// InputError.
void placeThings(Game& game);

}  // namespace gamecomic::sim
