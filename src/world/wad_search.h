// Finding the WAD that a session log or a scenario names: as written, next to the file that
// names it, then in the system's WAD folder (where Debian's freedoom package puts its WADs).
#pragma once

#include <filesystem>

#include "core/error.h"

namespace gamecomic::world {

inline constexpr const char* kSystemWadFolder = "/usr/share/games/doom";

// named: the WAD as written; besides: the folder of the file that names it. Throws an
// InputError at `where` listing the places looked at when none holds the WAD.
std::filesystem::path findWad(const std::filesystem::path& named,
                              const std::filesystem::path& besides, const FileLoc& where);

}  // namespace gamecomic::world
