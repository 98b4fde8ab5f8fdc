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
  NavGraph nav;
};

// Reads the map from the WAD and builds its textures, mesh, zones and navigation graph.
// Bad or missing input is an InputError naming the WAD and the lump.
World loadWorld(const std::filesystem::path& wad, const std::string& mapName);
World loadWorld(const Wad& wad, const std::string& mapName);

}  // namespace gamecomic::world
