// Doors and lifts: their states from rest to away and back, and their sectors' heights.
#include "sim/mover.h"

#include <algorithm>
#include <glm/common.hpp>
#include <string>

#include "sim/game.h"

namespace gamecomic::sim {

bool Mover::start(int tick, int actor) {
  if (state == MoverState::kMovingAway || state == MoverState::kAway) {
    awayUntil = std::max(awayUntil, tick + waitTics());
    return false;
  }
  state = MoverState::kMovingAway;
  by = actor;
  return true;
}

MoverStep Mover::advance(int tick, const std::function<bool()>& occupied) {
  const double direction = away > rest ? 1 : -1;
  switch (state) {
    case MoverState::kAtRest:
      break;
    case MoverState::kMovingAway:
      current += direction * kDoorSpeed;
      if ((current - away) * direction >= 0) {
        current = away;
        state = MoverState::kAway;
        awayUntil = tick + waitTics();
      }
      break;
    case MoverState::kAway:
      if (tick >= awayUntil && (door ? !occupied() : true)) state = MoverState::kReturning;
      break;
    case MoverState::kReturning:
      if (door && occupied()) {
        state = MoverState::kMovingAway;  // something is in the way: open again, as Doom does
        return MoverStep::kReopened;
      }
      current -= direction * kDoorSpeed;
      if ((current - rest) * direction <= 0) {
        current = rest;
        state = MoverState::kAtRest;
        return MoverStep::kCameToRest;
      }
      break;
  }
  return MoverStep::kMoved;
}

Movers::Movers(const world::World& world, const world::Spatial& spatial) {
  // Each sector's bounding box: a body overlapping it keeps a door open.
  std::vector<glm::dvec2> lo(world.map.sectors.size(), glm::dvec2(1e18)),
      hi(world.map.sectors.size(), glm::dvec2(-1e18));
  for (const world::Linedef& line : world.map.linedefs) {
    for (int sector : {world.map.frontSector(line), world.map.backSector(line)}) {
      if (sector == world::kNoIndex) continue;
      for (int v : {line.v1, line.v2}) {
        const glm::dvec2 p(world.map.vertexes[v].x, world.map.vertexes[v].y);
        lo[sector] = glm::min(lo[sector], p);
        hi[sector] = glm::max(hi[sector], p);
      }
    }
  }
  moverOfSector_.assign(world.map.sectors.size(), -1);
  for (size_t s = 0; s < world.motions.size(); ++s) {
    const world::SectorMotion& motion = world.motions[s];
    if (!motion.door && !motion.lift) continue;
    const world::SectorHeights heights = spatial.heights(static_cast<int>(s));
    Mover mover;
    mover.sector = static_cast<int>(s);
    mover.door = motion.door;
    mover.rest = motion.door ? heights.ceiling : heights.floor;
    mover.away = motion.door ? std::max(motion.openCeiling, heights.floor + 1)
                             : motion.liftFloor(heights.floor);
    if (mover.away == mover.rest) continue;
    mover.current = mover.rest;
    mover.boundsMin = lo[s];
    mover.boundsMax = hi[s];
    moverOfSector_[s] = static_cast<int>(movers_.size());
    movers_.push_back(mover);
  }
}

Mover* Movers::ofSector(int sector) {
  if (sector < 0 || sector >= static_cast<int>(moverOfSector_.size())) return nullptr;
  const int index = moverOfSector_[sector];
  return index < 0 ? nullptr : &movers_[index];
}

namespace {

bool bodyInside(const Game& game, const Mover& mover) {
  for (const Actor& actor : game.actors) {
    if (!actor.alive) continue;
    const double r = actor.body.radius;
    if (actor.pos.x + r >= mover.boundsMin.x && actor.pos.x - r <= mover.boundsMax.x &&
        actor.pos.y + r >= mover.boundsMin.y && actor.pos.y - r <= mover.boundsMax.y) {
      return true;
    }
  }
  return false;
}

}  // namespace

void startMover(Game& game, int sector, int by) {
  Mover* mover = game.movers.ofSector(sector);
  if (!mover || !mover->start(game.tick, by)) return;
  Event& event = game.logger.event(mover->door ? "door" : "lift", game.actors[by].entity);
  event.on = true;
  event.extra["sector"] = std::to_string(sector);
}

void moveMovers(Game& game) {
  for (Mover& mover : game.movers.all()) {
    if (mover.state == MoverState::kAtRest) continue;
    const MoverStep step = mover.advance(game.tick, [&] { return bodyInside(game, mover); });
    if (step == MoverStep::kReopened) continue;
    if (step == MoverStep::kCameToRest) {
      Event& event = game.logger.event(mover.door ? "door" : "lift", game.actors[mover.by].entity);
      event.on = false;
      event.extra["sector"] = std::to_string(mover.sector);
    }
    world::SectorHeights heights = game.spatial.heights(mover.sector);
    (mover.door ? heights.ceiling : heights.floor) = mover.current;
    game.spatial.setHeights(mover.sector, heights);
  }
}

}  // namespace gamecomic::sim
