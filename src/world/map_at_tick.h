// The map as it stands at a tick of a session: what the camera solver sees through and the
// renderer draws.
#pragma once

#include <utility>
#include <vector>

#include "log/session.h"
#include "world/world.h"

namespace gamecomic::world {

// Doors open and lifts lowered between the on and off of their "door" and "lift" events (whose
// sector attribute names the sector), as sectorMotions says they move. Build its mesh with
// buildMesh.
Map mapAtTick(const World& world, const Session& session, int tick);

// The floor and ceiling height of every sector: two maps with the same heights look the same.
std::vector<std::pair<int, int>> sectorHeights(const Map& map);

}  // namespace gamecomic::world
