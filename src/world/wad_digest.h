// The SHA-1 of a WAD, which a session log may give (wad-sha1) so that a WAD of the same name but
// other contents (another release of Freedoom, a modified map) is noticed before it is drawn.
//
//   const world::Wad wad = world::wadOfSession(session, logPath, options.wad, options.anyWad);
//   const world::World world = world::loadWorld(wad, session.world.map);
#pragma once

#include <filesystem>
#include <string>

#include "core/error.h"
#include "log/session.h"
#include "world/wad.h"

namespace gamecomic::world {

// 40 lowercase hex digits, of an opened WAD or of a file. The file's form throws InputError
// naming it when it cannot be read.
std::string wadSha1(const Wad& wad);
std::string wadSha1(const std::filesystem::path& file);

// The WAD a session log was played in, opened (read once): `given` (--wad) when not empty, else
// the one the log names, found as findWad finds it beside the log. Unless anyWad, its SHA-1 must
// be the log's wad-sha1 (when it gives one): a mismatch names both digests and --any-wad. The
// log's map must be in it. Throws InputError at the log's <world>.
Wad wadOfSession(const Session& session, const std::filesystem::path& logPath,
                 const std::filesystem::path& given, bool anyWad);

}  // namespace gamecomic::world
