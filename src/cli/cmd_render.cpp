// gamecomic render DIRECTING: renders, stylizes and letters every frame of a directing script
// into a folder of panels (paper §7).
#include <memory>
#include <string>
#include <thread>

#include "cli/commands.h"
#include "core/progress.h"
#include "core/style_sheet.h"
#include "director/directing_io.h"
#include "log/reader.h"
#include "panels/panels.h"
#include "publish/publish.h"
#include "render/gl_context.h"
#include "render/session_views.h"
#include "world/level_names.h"
#include "world/wad_digest.h"

namespace gamecomic::cli {
namespace {

namespace fs = std::filesystem;

struct RenderOptions {
  std::string directing;
  std::string log;
  std::string wad;
  bool anyWad = false;
  std::string style;
  std::string styleSheet = "classic";
  int jobs = 0;
  std::string output;
};

void runRender(const RenderOptions& options) {
  // Everything is read and checked before the first frame is rendered.
  const director::DirectingScript script = director::readDirecting(options.directing);
  const StyleSheet sheet = StyleSheet::load(options.styleSheet, {publish::dataDir() / "styles"});
  panels::PanelsConfig config = panels::readPanelsConfig(sheet);
  if (!options.style.empty()) {
    config.stylize.style =
        options.style == "focus" ? stylize::Style::kFocus : stylize::Style::kCartoon;
  }
  config.jobs = options.jobs > 0
                    ? options.jobs
                    : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const fs::path logPath = !options.log.empty() ? fs::path(options.log)
                           : fs::path(script.logPath).is_absolute()
                               ? fs::path(script.logPath)
                               : fs::path(options.directing).parent_path() / script.logPath;
  const Session session = readSession(logPath);
  if (session.findEntity(script.pov) < 0) {
    throw InputError({options.directing, 0}, "its point of view '" + script.pov +
                                                 "' is not an entity of " + logPath.string());
  }
  const world::Wad wad = world::wadOfSession(session, logPath, options.wad, options.anyWad);
  const world::World world = world::loadWorld(wad, session.world.map, world::Navigation::kSkipped);
  config.levelName = world::levelName(wad, session.world.map).value_or("");
  render::GlContext context;
  render::SessionViews views(world, session, context);
  ProgressBar bar("render", static_cast<long>(script.frameCount()));
  panels::makePanels(script, session, views, config, options.output, nullptr,
                     [&bar](int done, int) { bar.update(done); });
  bar.finish();
}

}  // namespace

void addRenderCommand(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* command = app.add_subcommand(
      "render", "Render, stylize and letter the frames of a directing script into panels");
  command->add_option("DIRECTING", options->directing, "directing script (XML)")->required();
  command->add_option("--log", options->log,
                      "the session log (default: the one the directing script names)");
  command->add_option("--wad", options->wad, "the WAD (default: the one the session log names)");
  command->add_flag("--any-wad", options->anyWad,
                    "go on when the WAD's SHA-1 is not the one the log gives (wad-sha1)");
  command->add_option("--style", options->style, "cartoon or focus (default: the style sheet's)")
      ->check(CLI::IsMember({"cartoon", "focus"}));
  command
      ->add_option("--style-sheet", options->styleSheet,
                   std::string("a shipped style (") + shippedStyleWords() + ") or a file")
      ->capture_default_str();
  command->add_option("--jobs", options->jobs, "threads for stylization (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("-o,--output", options->output, "folder for the panels and panels.xml")
      ->required();
  command->callback([options] { runRender(*options); });
}

}  // namespace gamecomic::cli
