// The map as it stands at a tick of a session (see map_at_tick.h).
#include "world/map_at_tick.h"

#include <map>

#include "core/text.h"

namespace gamecomic::world {

Map mapAtTick(const World& world, const Session& session, int tick) {
  Map map = world.map;
  std::map<int, bool> moved;  // sector -> door (true) or lift (false), while on
  for (const Tick& logged : session.ticks) {
    if (logged.t > tick) break;
    for (const Event& event : logged.events) {
      if ((event.kind != "door" && event.kind != "lift") || !event.on) continue;
      const auto found = event.extra.find("sector");
      if (found == event.extra.end()) continue;
      const auto sector = parseInteger(found->second);
      if (!sector || *sector < 0 || static_cast<size_t>(*sector) >= map.sectors.size()) continue;
      if (*event.on) {
        moved[static_cast<int>(*sector)] = event.kind == "door";
      } else {
        moved.erase(static_cast<int>(*sector));
      }
    }
  }
  for (const auto& [sector, door] : moved) {
    const auto index = static_cast<size_t>(sector);
    if (index >= world.motions.size()) continue;
    const SectorMotion& motion = world.motions[index];
    if (door && motion.door)
      map.sectors[index].ceilingHeight = static_cast<int>(motion.openCeiling);
    if (!door && motion.lift) {
      Sector& moving = map.sectors[index];
      moving.floorHeight = static_cast<int>(motion.liftFloor(moving.floorHeight));
    }
  }
  return map;
}

std::vector<std::pair<int, int>> sectorHeights(const Map& map) {
  std::vector<std::pair<int, int>> heights;
  heights.reserve(map.sectors.size());
  for (const Sector& sector : map.sectors)
    heights.emplace_back(sector.floorHeight, sector.ceilingHeight);
  return heights;
}

}  // namespace gamecomic::world
