// The names a WAD gives its levels: the strings HUSTR_1..HUSTR_32 (MAP01..MAP32) and HUSTR_E1M1
// (E1M1) of the [STRINGS] section of its DEHACKED lump, as Freedoom and Boom-compatible mods
// write them, "HUSTR_1 = MAP01: Hydroelectric Plant".
//
//   levelName(Wad::open(kFreedoom2Path), "MAP01");  // "Hydroelectric Plant"
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "world/wad.h"

namespace gamecomic::world {

// The map's name as the WAD gives it, without the level's id before it ("MAP01: ", "C2M5: ",
// "level 1: "), in UTF-8 with no control character; nullopt when the WAD has no DEHACKED lump,
// names no such map, or its name is only the map's id. Any bytes are read without error.
std::optional<std::string> levelName(const Wad& wad, std::string_view mapName);

}  // namespace gamecomic::world
