// gamecomic simulate: plays a session of bots and monsters in a Doom map and writes its log.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "cli/session_output.h"
#include "core/atomic_file.h"
#include "core/progress.h"
#include "core/text.h"
#include "log/writer.h"
#include "sim/scenario.h"
#include "sim/simulator.h"
#include "world/wad_digest.h"
#include "world/wad_search.h"
#include "world/world.h"

namespace gamecomic::cli {
namespace {

struct SimulateOptions {
  std::string scenario;
  std::string map;
  std::string wad;
  std::string players = "green,blue";
  double seconds = 160;
  uint64_t seed = 1;
  bool noMonsters = false;
  std::string mode = "coop";
  std::string truth;
  std::string output;
};

void runSimulate(const SimulateOptions& options, CLI::App& command) {
  sim::Scenario scenario;
  if (!options.scenario.empty()) {
    for (const char* flag :
         {"--map", "--players", "--seconds", "--seed", "--no-monsters", "--mode"}) {
      if (command.count(flag))
        throw UsageError(std::string(flag) + " cannot be given with --scenario");
    }
    scenario = sim::readScenario(options.scenario);
  } else {
    if (options.map.empty()) throw UsageError("give --scenario FILE or --map NAME");
    scenario.source = "the command line";
    scenario.map = options.map;
    scenario.wad = "freedoom2.wad";
    scenario.seconds = options.seconds;
    scenario.seed = options.seed;
    scenario.monsters = !options.noMonsters;
    scenario.mode = options.mode == "deathmatch" ? sim::Mode::kDeathmatch : sim::Mode::kCoop;
    const auto ids = splitList(options.players);
    if (ids.empty() || ids.size() > 4)
      throw UsageError("--players takes one to four ids, such as green,blue");
    scenario.players = sim::defaultPlayers(ids);
    scenario.wadLoc = scenario.mapLoc = FileLoc{"--map", 0};
  }
  if (!options.wad.empty()) {
    scenario.wad = options.wad;
    scenario.wadLoc = FileLoc{"--wad", 0};
  }
  const std::filesystem::path besides = options.scenario.empty()
                                            ? std::filesystem::path()
                                            : std::filesystem::path(options.scenario).parent_path();
  const std::filesystem::path wadPath = world::findWad(scenario.wad, besides, scenario.wadLoc);
  const world::Wad wad = world::Wad::open(wadPath);
  world::requireMap(wad, scenario.map, scenario.mapLoc);
  const world::World world = world::loadWorld(wad, scenario.map);
  // Both files appear, or neither; each is opened (and so checked) before the session is played.
  AtomicFile log(options.output);
  std::optional<AtomicFile> truth;
  if (!options.truth.empty()) truth.emplace(options.truth);
  ProgressBar bar("simulate", 1);
  sim::SimulationResult result =
      sim::simulate(scenario, world, wadPath.filename().string(), [&bar](int done, int total) {
        bar.update(static_cast<long>(done) * 1000 / std::max(1, total));
      });
  bar.finish();
  commitSession(result.session, result.truth, wad, log, truth);
}

}  // namespace

void addSimulateCommand(CLI::App& app) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* command = app.add_subcommand(
      "simulate", "Play a session of bots and monsters in a Doom map and log it");
  command->add_option("--scenario", options->scenario,
                      "scenario file (TOML), see samples/scenarios/");
  command->add_option("--map", options->map, "map to play: MAP01, E1M1 ...");
  command->add_option("--wad", options->wad,
                      "Doom-format WAD (default: freedoom2.wad from the freedoom package)");
  command->add_option("--players", options->players, "player ids, comma-separated (up to four)")
      ->capture_default_str();
  command->add_option("--seconds", options->seconds, "length of the session")
      ->check(CLI::Range(1.0, 3600.0))
      ->capture_default_str();
  command->add_option("--seed", options->seed, "random seed; the same seed gives the same log")
      ->check(kSeed)
      ->capture_default_str();
  command->add_flag("--no-monsters", options->noMonsters, "leave the map's monsters out");
  command->add_option("--mode", options->mode, "coop or deathmatch")
      ->check(CLI::IsMember({"coop", "deathmatch"}))
      ->capture_default_str();
  command->add_option(
      "--truth", options->truth,
      "also write the players' key beats (kills, deaths, power-ups, conversations) here, as XML");
  command->add_option("-o,--output", options->output, "session log to write")->required();
  command->callback([options, command] { runSimulate(*options, *command); });
}

}  // namespace gamecomic::cli
