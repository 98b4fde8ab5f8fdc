// The on-disk cache of interaction scripts, so that a further point of view or granularity of
// the same log costs little (the paper: 392 s once, then 3 s).
//
// One binary file per key, script-<key>.bin, versioned and checksummed. A file that is
// missing, of another version or key, truncated or corrupt is ignored and rebuilt, never
// trusted and never a crash.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "log/session.h"
#include "scener/interaction_script.h"
#include "scener/profile.h"

namespace gamecomic::scener {

struct CacheOptions {
  std::filesystem::path dir;  // Default: none, which computes the script every time
};

// ${XDG_CACHE_HOME:-$HOME/.cache}/gamecomic, or empty when neither variable is set.
std::filesystem::path defaultCacheDir();

// The cache file's bytes and their reading. decodeScript returns nullopt for anything that is
// not a complete script of this version with this key.
std::string encodeScript(const InteractionScript& script);
std::optional<InteractionScript> decodeScript(std::string_view bytes, uint64_t key);

std::filesystem::path scriptCachePath(const std::filesystem::path& dir, uint64_t key);

struct ScriptResult {
  InteractionScript script;
  bool fromCache = false;
  std::string warning;  // set when the cache could not be written (the result is still good)
};

// The script of this log and profile: from the cache when a good file is there, else computed
// and stored. REQUIRES: session was parsed from the bytes whose ContentHash is logHash.
ScriptResult obtainInteractionScript(const Session& session, uint64_t logHash,
                                     const Profile& profile, const CacheOptions& cache);

}  // namespace gamecomic::scener
