// A 160 s session (5600 tics) on MAP01 with two and with four players and all the map's
// monsters: simulation time, log size and events by kind (the paper's 5574 ticks were 6.3 MB).
#include <benchmark/benchmark.h>

#include <map>
#include <sstream>

#include "log/writer.h"
#include "sim/simulator.h"
#include "world/wad.h"
#include "world/world.h"

namespace {

const gamecomic::world::World& map01() {
  static const auto world = gamecomic::world::loadWorld(gamecomic::world::kFreedoom2Path, "MAP01");
  return world;
}

void BM_Simulate160Seconds(benchmark::State& state) {
  gamecomic::sim::Scenario scenario;
  scenario.map = "MAP01";
  scenario.seconds = 160;
  scenario.seed = 1;
  const std::vector<std::string> ids = {"green", "blue", "brown", "red"};
  scenario.players = gamecomic::sim::defaultPlayers({ids.begin(), ids.begin() + state.range(0)});
  gamecomic::sim::SimulationResult result;
  for (auto _ : state) {
    result = gamecomic::sim::simulate(scenario, map01(), "freedoom2.wad");
    benchmark::DoNotOptimize(result.session.ticks.size());
  }
  std::ostringstream out;
  gamecomic::writeSession(result.session, out);
  state.counters["log_MB"] = static_cast<double>(out.str().size()) / 1e6;
  std::map<std::string, int> kinds;
  for (const auto& tick : result.session.ticks) {
    for (const auto& event : tick.events) ++kinds[event.kind];
  }
  for (const auto& [kind, count] : kinds) state.counters[kind] = count;
}
BENCHMARK(BM_Simulate160Seconds)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);

void BM_LoadMap01(benchmark::State& state) {
  for (auto _ : state) {
    auto world = gamecomic::world::loadWorld(gamecomic::world::kFreedoom2Path, "MAP01");
    benchmark::DoNotOptimize(world.nav.nodes.size());
  }
}
BENCHMARK(BM_LoadMap01)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
