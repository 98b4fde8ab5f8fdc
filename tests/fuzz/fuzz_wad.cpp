// Fuzz target: the WAD reader, the names it gives its levels, and everything built from a map
// in it (lumps, textures, mesh, zones, navigation graph).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "world/level_names.h"
#include "world/map.h"
#include "world/wad.h"
#include "world/world.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const gamecomic::world::Wad wad =
        gamecomic::world::Wad::fromBytes("fuzz.wad", std::vector<uint8_t>(data, data + size));
    const std::vector<std::string> maps = gamecomic::world::mapNames(wad);
    for (const char* map : {"MAP01", "E1M1"}) gamecomic::world::levelName(wad, map);
    for (const std::string& map : maps) gamecomic::world::levelName(wad, map);
    if (!maps.empty()) gamecomic::world::loadWorld(wad, maps.front());
  } catch (const gamecomic::InputError&) {
  }
  return 0;
}
