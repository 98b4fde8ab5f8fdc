// Loading a whole world: map, textures, mesh, moving sectors, spatial index, zones, nav graph.
#include "world/world.h"

namespace gamecomic::world {

World loadWorld(const Wad& wad, const std::string& mapName, Navigation navigation) {
  World world;
  world.map = readMap(wad, mapName);
  world.textures = loadTextures(wad, world.map);
  world.mesh = buildMesh(world.map, world.textures);
  world.motions = sectorMotions(world.map);
  world.spatial = Spatial(world.map);
  world.zones = buildZones(world.map, world.motions);
  if (navigation == Navigation::kBuilt) world.nav = buildNavGraph(world.map, world.motions);
  return world;
}

World loadWorld(const std::filesystem::path& wad, const std::string& mapName,
                Navigation navigation) {
  return loadWorld(Wad::open(wad), mapName, navigation);
}

}  // namespace gamecomic::world
