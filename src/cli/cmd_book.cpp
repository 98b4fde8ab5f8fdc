// gamecomic book LOG and gamecomic demo: every stage at once, for several points of view and
// levels of detail, into one folder of books with one gallery.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "core/progress.h"
#include "core/text.h"
#include "log/writer.h"
#include "pipeline/pipeline.h"
#include "publish/publish.h"
#include "scener/script_cache.h"
#include "sim/scenario.h"
#include "sim/simulator.h"
#include "world/wad_digest.h"
#include "world/wad_search.h"
#include "world/world.h"

namespace gamecomic::cli {
namespace {

namespace fs = std::filesystem;

struct BookOptions {
  std::string log;
  std::string povs;
  std::string levels = "1,2,3,4";
  std::string styleSheet = "classic";
  std::string style;
  std::string formats;
  std::string wad;
  bool anyWad = false;
  int jobs = 0;
  uint64_t seed = 1;
  bool report = false;
  std::string truth;
  std::string date;
  std::string output;
};

pipeline::BookRequest requestFrom(const BookOptions& options) {
  pipeline::BookRequest request;
  request.log = options.log;
  request.povs = splitList(options.povs);
  request.levels.clear();
  for (const std::string& level : splitList(options.levels)) {
    const auto value = parseInteger(level);
    if (!value) throw UsageError("--lod: '" + level + "' is not a level of detail (1 to 4)");
    request.levels.push_back(static_cast<int>(*value));
  }
  request.styleSheet = options.styleSheet;
  if (!options.style.empty()) request.style = options.style;
  request.formats = splitList(options.formats);
  request.wad = options.wad;
  request.anyWad = options.anyWad;
  request.cacheDir = scener::defaultCacheDir();
  request.jobs = options.jobs;
  request.seed = options.seed;
  request.report = options.report || !options.truth.empty();
  request.truth = options.truth;
  request.date = options.date;
  request.output = options.output;
  return request;
}

void printSummary(const pipeline::BookSummary& summary, const fs::path& output) {
  for (const auto& warning : summary.warnings)
    std::fprintf(stderr, "gamecomic: warning: %s\n", terminalSafe(warning).c_str());
  for (const auto& made : summary.books) {
    std::printf("%s: %d frame%s on %d page%s\n", (output / made.id).string().c_str(), made.frames,
                made.frames == 1 ? "" : "s", made.pages, made.pages == 1 ? "" : "s");
  }
  std::printf(
      "%d pictures rendered (and %d again larger for print), %d shared between books; the "
      "gallery is %s\n",
      summary.panelsRendered, summary.printsRendered, summary.panelsShared,
      (output / "index.html").string().c_str());
}

pipeline::BookSummary runBooks(const pipeline::BookRequest& request) {
  // A bar on a terminal, a line a stage otherwise.
  ProgressBar bar("book", 1000, true);
  const auto summary =
      pipeline::makeBooks(request, [&bar](const std::string& stage, int done, int total) {
        bar.update(1000L * done / std::max(1, total), stage);
      });
  bar.finish();
  return summary;
}

void addBookOptions(CLI::App* command, BookOptions& options) {
  command
      ->add_option("--style-sheet", options.styleSheet,
                   std::string("a shipped style (") + shippedStyleWords() + ") or a file")
      ->capture_default_str();
  command->add_option("--style", options.style, "cartoon or focus (default: the style sheet's)")
      ->check(CLI::IsMember({"cartoon", "focus"}));
  command->add_option("--formats", options.formats,
                      "comma-separated: pdf,svg,png,html,cbz (default: all)");
  command->add_option("--jobs", options.jobs, "threads for the panels (default: every core)");
  command->add_flag(
      "--report", options.report,
      "also write each book's figures to <book>/report.json (frames, main entity seen, "
      "balloons over the foreground, foreground lost to pruning, key beats shown when the truth is "
      "known)");
}

}  // namespace

void addBookCommand(CLI::App& app) {
  auto options = std::make_shared<BookOptions>();
  CLI::App* command = app.add_subcommand(
      "book", "Make the books of a session log: every stage, several points of view and levels");
  command->add_option("LOG", options->log, "session log (XML)")->required();
  command->add_option("--pov", options->povs,
                      "points of view, comma-separated (default: every player)");
  command
      ->add_option("--lod", options->levels,
                   "levels of detail, comma-separated, 1 (highlights) to 4 (detailed)")
      ->capture_default_str();
  addBookOptions(command, *options);
  command->add_option("--wad", options->wad, "the WAD (default: the one the log names)");
  command->add_flag("--any-wad", options->anyWad,
                    "go on when the WAD's SHA-1 is not the one the log gives (wad-sha1)");
  command->add_option("--seed", options->seed, "seed of the layout's random panel sizes")
      ->check(kSeed)
      ->capture_default_str();
  command->add_option(
      "--truth", options->truth,
      "the simulator's key beats (simulate --truth): the report also gives the share of them "
      "each book shows (implies --report)");
  command->add_option("--date", options->date,
                      "when the session was played, YYYY-MM-DD or YYYY-MM-DDThh:mm:ss: the books "
                      "and their files carry it, unless SOURCE_DATE_EPOCH is set");
  command->add_option("-o,--output", options->output, "folder for the books and the gallery")
      ->required();
  command->callback([options] {
    const auto request = requestFrom(*options);
    printSummary(runBooks(request), request.output);
  });
}

void addDemoCommand(CLI::App& app) {
  auto options = std::make_shared<BookOptions>();
  options->output = "out/demo";
  CLI::App* command = app.add_subcommand("demo",
                                         "Simulate Green and Blue against the monsters of "
                                         "Freedoom's MAP01, then make all their books");
  addBookOptions(command, *options);
  command
      ->add_option("-o,--output", options->output,
                   "folder for the session, the books and the gallery")
      ->capture_default_str();
  command->callback([options] {
    const fs::path scenarioPath = publish::dataDir() / "samples" / "scenarios" / "demo.toml";
    const sim::Scenario scenario = sim::readScenario(scenarioPath);
    const fs::path wadPath =
        world::findWad(scenario.wad, scenarioPath.parent_path(), scenario.wadLoc);
    const world::Wad wad = world::Wad::open(wadPath);
    const world::World world = world::loadWorld(wad, scenario.map);
    fs::create_directories(options->output);
    ProgressBar bar("simulate", 1000);
    sim::SimulationResult result =
        sim::simulate(scenario, world, wadPath.filename().string(),
                      [&bar](int done, int total) { bar.update(1000L * done / total); });
    bar.finish();
    result.session.world.wadSha1 = world::wadSha1(wad);
    const fs::path log = fs::path(options->output) / "session.xml";
    writeSessionFile(result.session, log);
    const fs::path truth = fs::path(options->output) / "truth.xml";
    writeTruthFile(truthOf(result.truth, result.session.tickrate, result.session.playerIds()),
                   truth);
    BookOptions books = *options;
    books.truth = truth.string();
    books.log = log.string();
    books.povs = "green,blue";
    books.wad = wadPath.string();
    const auto request = requestFrom(books);
    printSummary(runBooks(request), request.output);
  });
}

}  // namespace gamecomic::cli
