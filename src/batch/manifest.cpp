#include "batch/manifest.h"

#include <algorithm>
#include <map>

#include "core/atomic_file.h"
#include "core/strict_toml.h"
#include "core/text.h"
#include "publish/publish.h"

namespace gamecomic::batch {
namespace {

namespace fs = std::filesystem;

fs::path resolved(const fs::path& path, const fs::path& baseDir) {
  return path.is_absolute() || baseDir.empty() ? path : baseDir / path;
}

// A shipped style is a bare name; anything that looks like a file is the manifest's own.
std::string styleSheetFrom(const std::string& value, const fs::path& baseDir) {
  const bool file = value.find('/') != std::string::npos ||
                    (value.size() > 5 && value.substr(value.size() - 5) == ".toml");
  return file ? resolved(value, baseDir).string() : value;
}

ManifestSession sessionFrom(StrictTable& table, const fs::path& baseDir) {
  ManifestSession session;
  session.loc = table.loc();
  const std::string log = table.string("log", "");
  if (log.empty()) table.fail("log", "every [[session]] needs a log");
  session.log = resolved(log, baseDir);
  session.povs = table.strings("pov");
  if (table.has("lod")) {
    session.levels.clear();
    for (const long long level : table.integers("lod", {1, 4}))
      session.levels.push_back(static_cast<int>(level));
    if (session.levels.empty()) table.fail("lod", "give at least one level of detail");
  }
  session.styleSheet = styleSheetFrom(table.string("style-sheet", "classic"), baseDir);
  const std::string truth = table.string("truth", "");
  if (!truth.empty()) session.truth = resolved(truth, baseDir);
  session.formats = table.strings("formats");
  for (const std::string& format : session.formats) {
    const auto& known = publish::formatNames();
    if (std::find(known.begin(), known.end(), format) == known.end()) {
      table.fail("formats", "unknown format '" + format + "'" + didYouMean(format, known) +
                                "; formats: " + join(known, ","));
    }
  }
  session.date = table.date("date");
  session.seed = static_cast<uint64_t>(table.integer("seed", 1, {0, 9.2e18}));
  session.report = table.boolean("report", !session.truth.empty());
  session.anyWad = table.boolean("any-wad", false);
  table.finish();
  session.folder = fileNameFor(fs::path(log).stem().string());
  return session;
}

}  // namespace

Manifest parseManifest(const std::string& text, const std::string& name, const fs::path& baseDir) {
  const TomlDocument document = TomlDocument::parse(text, name);
  StrictTable root = document.root();
  Manifest manifest;
  manifest.source = name;
  manifest.shards = static_cast<int>(root.integer("shards", 0, {1, 100000}));
  // By folder name in lower case: names that differ only by case are one folder on macOS,
  // Windows and exFAT, where books are unpacked and shared.
  std::map<std::string, std::pair<std::string, FileLoc>> folders;
  for (StrictTable& table : root.tableArray("session")) {
    ManifestSession session = sessionFrom(table, baseDir);
    const std::string key = asciiLower(session.folder);
    const auto [place, fresh] = folders.emplace(key, std::make_pair(session.folder, session.loc));
    if (!fresh) {
      const auto& [otherFolder, otherLoc] = place->second;
      const std::string how =
          otherFolder == session.folder
              ? "as those of the session at line " + std::to_string(otherLoc.line) + " do"
              : "which is '" + otherFolder + "/' of the session at line " +
                    std::to_string(otherLoc.line) + " on file systems that ignore case";
      throw InputError(session.loc, "this session's books would go to '" + session.folder + "/', " +
                                        how + ": the logs' file names must differ");
    }
    manifest.sessions.push_back(std::move(session));
  }
  root.finish();
  if (manifest.sessions.empty())
    throw InputError(FileLoc{name, 1}, "the manifest names no [[session]]");
  return manifest;
}

Manifest readManifest(const fs::path& path) {
  return parseManifest(readWholeFile(path), path.string(), path.parent_path());
}

}  // namespace gamecomic::batch
