// The SHA-1 of a WAD, which a session log may give (wad-sha1) so that a WAD of the same name but
// other contents (another release of Freedoom, a modified map) is noticed before it is drawn.
//
//   world::checkWadDigest(wadPath, session.world.wadSha1, session.locate(session.world.loc));
#pragma once

#include <filesystem>
#include <string>

#include "core/error.h"
#include "log/session.h"

namespace gamecomic::world {

// 40 lowercase hex digits. Throws InputError naming the file when it cannot be read.
std::string wadSha1(const std::filesystem::path& wad);

// Throws InputError at `where` when `expected` (the log's wad-sha1; nothing is checked when it is
// empty) is not the SHA-1 of the WAD, naming both digests and the --any-wad flag that goes on
// anyway.
void checkWadDigest(const std::filesystem::path& wad, const std::string& expected,
                    const FileLoc& where);

// The WAD a session log was played in: `given` (--wad) when not empty, else the one the log
// names, found as findWad finds it beside the log; then its SHA-1 checked against the log's
// wad-sha1 unless anyWad. Throws InputError at the log's <world>.
std::filesystem::path wadOfSession(const Session& session, const std::filesystem::path& logPath,
                                   const std::filesystem::path& given, bool anyWad);

}  // namespace gamecomic::world
