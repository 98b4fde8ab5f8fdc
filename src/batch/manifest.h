// The manifest of a batch: the sessions to make books of, each with the options `book` would
// take for it. The file form is docs/formats/manifest.md.
//
//   const Manifest manifest = readManifest("sessions.toml");
//   for (const ManifestSession& session : manifest.sessions) ...  // session.folder: OUT/<folder>
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"

namespace gamecomic::batch {

struct ManifestSession {
  std::filesystem::path log;  // as the manifest names it, resolved against the manifest's folder
  std::vector<std::string> povs;        // empty: every player
  std::vector<int> levels{1, 2, 3, 4};  // levels of detail
  std::string styleSheet = "classic";   // a shipped style, or a file resolved like log
  std::filesystem::path truth;          // empty: no key beats known
  std::vector<std::string> formats;     // empty: every format
  std::string date;                     // YYYY-MM-DD[Thh:mm:ss] or empty
  uint64_t seed = 1;
  bool report = false;
  bool anyWad = false;  // go on when the WAD's SHA-1 is not the log's wad-sha1
  std::string folder;   // where its books go under the batch's output: the log's stem, made safe
  FileLoc loc;          // its [[session]] table, for messages
};

struct Manifest {
  std::string source;
  int shards = 0;  // the shard count for schedulers that do not tell it (0: not given)
  std::vector<ManifestSession> sessions;
};

// Strict: unknown keys, values of the wrong type, two sessions whose books would share a
// folder, are InputErrors at their line. Paths are not checked for existence here: a missing log
// fails its own session, not the batch.
Manifest parseManifest(const std::string& text, const std::string& name,
                       const std::filesystem::path& baseDir);
Manifest readManifest(const std::filesystem::path& path);

}  // namespace gamecomic::batch
