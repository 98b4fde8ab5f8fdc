// The world stage's entry point: everything about one map of a WAD that later stages use.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "world/map.h"
#include "world/mesh.h"
#include "world/spatial.h"
#include "world/textures.h"
#include "world/things.h"
#include "world/wad.h"
#include "world/zones.h"

namespace gamecomic::world {

struct World {
  Map map;
  TextureSet textures;
  Mesh mesh;
  std::vector<SectorMotion> motions;  // per sector: door, lift
  Spatial spatial;
  Zones zones;
  NavGraph nav;  // empty when loaded with Navigation::kSkipped
};

// What to build beyond the map, its textures, mesh, moving sectors, spatial index and zones:
// the navigation graph only the simulator's bots need.
enum class Navigation { kBuilt, kSkipped };

// Reads the map from the WAD and builds its textures, mesh, zones and (unless skipped) its
// navigation graph. Bad or missing input is an InputError naming the WAD and the lump; a map
// beyond what the navigation graph can cover is one too.
World loadWorld(const std::filesystem::path& wad, const std::string& mapName,
                Navigation navigation = Navigation::kBuilt);
World loadWorld(const Wad& wad, const std::string& mapName,
                Navigation navigation = Navigation::kBuilt);

}  // namespace gamecomic::world
