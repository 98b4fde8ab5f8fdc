// gamecomic scene LOG --pov ID: cuts a session log into scenes for one point of view (§5) and
// writes the scened log the director reads, and on request the paper's Figure 3 for it.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hash.h"
#include "core/text.h"
#include "log/reader.h"
#include "scener/plot.h"
#include "scener/profile.h"
#include "scener/scened_io.h"
#include "scener/scener.h"
#include "scener/script_cache.h"

namespace gamecomic::cli {
namespace {

namespace fs = std::filesystem;

struct SceneOptions {
  std::string log;
  std::string pov;
  std::optional<double> granularity;
  std::string profile;
  std::string plot;
  std::string cacheDir;
  bool noCache = false;
  std::string output;
};

// The log as the scened file should name it: relative to the scened file's folder when the two
// share a top folder (so a folder of outputs can move as a whole), else absolute.
std::string logPathFrom(const fs::path& log, const fs::path& output) {
  std::error_code error;
  const fs::path absoluteLog = fs::weakly_canonical(fs::absolute(log), error);
  if (error) return log.string();
  const fs::path folder = fs::weakly_canonical(fs::absolute(output).parent_path(), error);
  if (error) return absoluteLog.string();
  auto top = [](const fs::path& path) {
    auto part = path.begin();
    return ++part == path.end() ? fs::path() : *part;  // the component after the root
  };
  if (top(absoluteLog) != top(folder)) return absoluteLog.string();
  const fs::path relative = absoluteLog.lexically_relative(folder);
  return relative.empty() ? absoluteLog.string() : relative.string();
}

void requireFolderOf(const fs::path& file, const char* option) {
  const fs::path folder = fs::absolute(file).parent_path();
  if (!fs::is_directory(folder)) {
    throw UsageError(std::string(option) + " " + file.string() + ": the folder " + folder.string() +
                     " does not exist");
  }
}

void runScene(const SceneOptions& options) {
  // Everything that can be checked before the work is checked first.
  requireFolderOf(options.output, "-o");
  if (!options.plot.empty()) {
    const std::string extension = fs::path(options.plot).extension().string();
    if (extension != ".svg" && extension != ".png") {
      throw UsageError("--plot " + options.plot + ": the file must end in .svg or .png");
    }
    requireFolderOf(options.plot, "--plot");
  }
  const scener::Profile profile =
      options.profile.empty() ? scener::defaultProfile() : scener::loadProfile(options.profile);
  const std::string bytes = readWholeFile(options.log);
  const Session session = parseSession(bytes, options.log);
  scener::findPointOfView(session, options.pov);

  scener::CacheOptions cache;
  if (!options.noCache)
    cache.dir = options.cacheDir.empty() ? scener::defaultCacheDir() : fs::path(options.cacheDir);
  const ContentHash logHash = ContentHash().add(bytes);
  const scener::ScriptResult script =
      scener::obtainInteractionScript(session, logHash.value(), profile, cache);
  if (!script.warning.empty())
    std::fprintf(stderr, "gamecomic: warning: %s\n", terminalSafe(script.warning).c_str());

  scener::ScenerConfig config;
  config.pov = options.pov;
  config.granularity = options.granularity;
  config.logPath = logPathFrom(options.log, options.output);
  config.logHash = logHash.hex();
  std::vector<std::string> warnings;
  const scener::ScenedStory story =
      scener::sceneStory(session, script.script, profile, config, &warnings);
  for (const std::string& warning : warnings)
    std::fprintf(stderr, "gamecomic: warning: %s\n", terminalSafe(warning).c_str());

  scener::writeScenedFile(story, options.output);
  if (!options.plot.empty()) scener::plotStory(story, options.plot);

  size_t events = 0;
  for (const scener::Scene& scene : story.scenes) events += scene.events.size();
  std::printf(
      "%s: %zu of %zu scenes interesting, %zu events (interaction script %s)\n", story.pov.c_str(),
      story.scenes.size(), story.cuts.size() + 1, events,
      script.fromCache
          ? "from the cache"
          : (cache.dir.empty() || !script.warning.empty() ? "computed" : "computed and cached"));
}

}  // namespace

void addSceneCommand(CLI::App& app) {
  auto options = std::make_shared<SceneOptions>();
  CLI::App* command =
      app.add_subcommand("scene", "Cut a session log into scenes for one point of view");
  command->add_option("LOG", options->log, "session log (XML)")->required();
  command->add_option("--pov", options->pov, "id of the point-of-view entity")->required();
  command
      ->add_option("--granularity", options->granularity,
                   "scenes are where h is at or above this (default: the profile's)")
      ->check(kFiniteNumber);
  command->add_option("--profile", options->profile,
                      "scener profile (TOML); default: the built-in one");
  command->add_option("--plot", options->plot,
                      "also draw l, h, the cuts and the thresholds (.svg or .png)");
  auto* cacheDir = command->add_option("--cache-dir", options->cacheDir,
                                       "where interaction scripts are cached "
                                       "(default: ${XDG_CACHE_HOME:-$HOME/.cache}/gamecomic)");
  command
      ->add_flag("--no-cache", options->noCache, "compute the interaction script, do not cache it")
      ->excludes(cacheDir);
  command->add_option("-o,--output", options->output, "the scened log to write (XML)")->required();
  command->callback([options] { runScene(*options); });
}

}  // namespace gamecomic::cli
