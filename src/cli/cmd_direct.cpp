// gamecomic direct SCENED: turns a scened log at a level of detail into a directing script (§6)
// with a camera solved for every frame (§7), and on request the paper's Figures 6 and 7.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hash.h"
#include "core/progress.h"
#include "core/text.h"
#include "director/camera_solver.h"
#include "director/directing_io.h"
#include "director/director.h"
#include "director/pictures.h"
#include "log/reader.h"
#include "panels/panels.h"
#include "publish/publish.h"
#include "render/gl_context.h"
#include "render/session_views.h"
#include "scener/scened_io.h"
#include "world/level_names.h"
#include "world/wad_digest.h"
#include "world/world.h"

namespace gamecomic::cli {
namespace {

namespace fs = std::filesystem;

struct DirectOptions {
  std::string scened;
  std::optional<int> level;
  std::optional<double> threshold;
  std::string log;
  std::string wad;
  bool anyWad = false;
  std::string mapPicture;
  std::string candidatesPicture;
  std::optional<int> frame;
  std::string styleSheet = "classic";
  std::string output;
};

void requireFolderOf(const fs::path& file, const char* option) {
  const fs::path folder = fs::absolute(file).parent_path();
  if (!fs::is_directory(folder)) {
    throw UsageError(std::string(option) + " " + file.string() + ": the folder " + folder.string() +
                     " does not exist");
  }
}

// A file as the directing script names it: relative to the script's folder when the two share a
// top folder, else absolute.
std::string pathFrom(const fs::path& file, const fs::path& output) {
  std::error_code error;
  const fs::path absolute = fs::weakly_canonical(fs::absolute(file), error);
  if (error) return file.string();
  const fs::path folder = fs::weakly_canonical(fs::absolute(output).parent_path(), error);
  if (error) return absolute.string();
  auto top = [](const fs::path& path) {
    auto part = path.begin();
    return ++part == path.end() ? fs::path() : *part;
  };
  if (top(absolute) != top(folder)) return absolute.string();
  const fs::path relative = absolute.lexically_relative(folder);
  return relative.empty() ? absolute.string() : relative.string();
}

void runDirect(const DirectOptions& options) {
  // Everything that can be checked before the work is checked first.
  if (options.level.has_value() == options.threshold.has_value())
    throw UsageError("give one of --lod 1..4 and --threshold T");
  if (options.level && (*options.level < 1 || *options.level > 4))
    throw UsageError("--lod " + std::to_string(*options.level) + ": the level of detail is 1 to 4");
  requireFolderOf(options.output, "-o");
  if (!options.mapPicture.empty()) {
    const std::string extension = fs::path(options.mapPicture).extension().string();
    if (extension != ".svg" && extension != ".png")
      throw UsageError("--map-picture " + options.mapPicture +
                       ": the file must end in .svg or .png");
    requireFolderOf(options.mapPicture, "--map-picture");
  }
  if (options.candidatesPicture.empty() != !options.frame.has_value())
    throw UsageError("--candidates-picture and --frame N go together");
  if (!options.candidatesPicture.empty()) {
    if (fs::path(options.candidatesPicture).extension() != ".png")
      throw UsageError("--candidates-picture " + options.candidatesPicture +
                       ": the file must end in .png");
    requireFolderOf(options.candidatesPicture, "--candidates-picture");
  }

  const scener::ScenedStory story = scener::readScened(options.scened);
  const fs::path logPath =
      options.log.empty() ? scener::sessionLogPath(story, options.scened) : fs::path(options.log);
  if (!fs::exists(logPath)) {
    throw InputError(FileLoc{options.scened, 0}, "the session log " + logPath.string() +
                                                     " it names does not exist; give --log LOG");
  }
  const std::string bytes = readWholeFile(logPath);
  if (!story.logHash.empty() && ContentHash().add(bytes).hex() != story.logHash) {
    throw InputError(FileLoc{logPath.string(), 0}, "this is not the session log " + options.scened +
                                                       " was made from (its hash differs)");
  }
  const Session session = parseSession(bytes, logPath.string());

  const world::Wad wad = world::wadOfSession(session, logPath, options.wad, options.anyWad);
  director::DirectorConfig config;
  config.levelName = world::levelName(wad, session.world.map).value_or("");
  if (options.level) config.level = *options.level;
  config.threshold = options.threshold;
  config.scenedPath = pathFrom(options.scened, options.output);
  config.logPath = pathFrom(logPath, options.output);
  director::DirectingScript script = director::directStory(story, session, config);
  script.source = options.output;
  if (options.frame &&
      (*options.frame < 1 || static_cast<size_t>(*options.frame) > script.frameCount())) {
    throw UsageError("--frame " + std::to_string(*options.frame) + ": the script has frames 1 to " +
                     std::to_string(script.frameCount()));
  }

  const world::World world = world::loadWorld(wad, session.world.map, world::Navigation::kSkipped);
  render::GlContext context;
  render::SessionViews views(world, session, context);
  // Cameras are scored in the shape of the panels they will fill.
  const StyleSheet sheet = StyleSheet::load(options.styleSheet, {publish::dataDir() / "styles"});
  const panels::PanelsConfig panelsConfig = panels::readPanelsConfig(sheet);
  director::CameraSolver solver(world, session, views,
                                director::solverConfigFor(panelsConfig.width, panelsConfig.height));
  {
    ProgressBar progress("cameras", static_cast<long>(script.frameCount()));
    director::solveCameras(script, solver, &progress);
    progress.finish();
  }
  director::writeDirectingFile(script, options.output);

  if (!options.mapPicture.empty())
    director::drawDirectingMap(options.mapPicture, world, session, script);
  if (options.frame) {
    // Solve the frame's scene again up to it, so that the 180° rule remembers what it did.
    int left = *options.frame;
    for (const director::SceneDirective& directed : script.scenes) {
      if (left > static_cast<int>(directed.frames.size())) {
        left -= static_cast<int>(directed.frames.size());
        continue;
      }
      director::SceneMemory memory;
      memory.pov = script.pov;
      for (int i = 0; i < left; ++i) {
        const director::CameraSolution solution = solver.solve(
            directed.frames[static_cast<size_t>(i)], memory, FileLoc{options.output, 0});
        if (i + 1 == left)
          director::drawCandidateSheet(options.candidatesPicture, solver,
                                       directed.frames[static_cast<size_t>(i)], solution);
      }
      break;
    }
  }

  size_t framed = 0, visible = 0;
  for (const director::SceneDirective& directed : script.scenes) {
    for (const director::FrameDirective& frame : directed.frames) {
      if (frame.main.empty() || frame.shot == director::Shot::kFirstPerson || !frame.camera)
        continue;
      ++framed;
      if (frame.camera->mainPixels > 0) ++visible;
    }
  }
  std::printf(
      "%s at threshold %s: %zu scenes, %zu frames; the main entity is seen in %zu of %zu frames\n",
      script.pov.c_str(), formatNumber(script.threshold).c_str(), script.scenes.size(),
      script.frameCount(), visible, framed);
}

}  // namespace

void addDirectCommand(CLI::App& app) {
  auto options = std::make_shared<DirectOptions>();
  CLI::App* command = app.add_subcommand(
      "direct", "Direct a scened log: the frames that tell each scene, with a camera for each");
  command->add_option("SCENED", options->scened, "scened log (XML)")->required();
  command->add_option("--lod", options->level, "level of detail, 1 (highlights) to 4 (detailed)");
  command->add_option("--threshold", options->threshold, "an explicit threshold on the smoothed l")
      ->check(kFiniteNumber);
  command->add_option("--log", options->log,
                      "the session log (default: the one the scened log names)");
  command->add_option("--wad", options->wad, "the WAD (default: the one the session log names)");
  command->add_flag("--any-wad", options->anyWad,
                    "go on when the WAD's SHA-1 is not the one the log gives (wad-sha1)");
  command->add_option("--map-picture", options->mapPicture,
                      "also draw the map with the path and the cameras (.svg or .png)");
  command->add_option("--candidates-picture", options->candidatesPicture,
                      "also draw the candidate cameras of frame N (.png)");
  command->add_option("--frame", options->frame, "the frame for --candidates-picture, from 1");
  command->add_option("--style-sheet", options->styleSheet,
                      "the style sheet whose panels the cameras are framed for (default: classic)");
  command->add_option("-o,--output", options->output, "the directing script to write (XML)")
      ->required();
  command->callback([options] { runDirect(*options); });
}

}  // namespace gamecomic::cli
