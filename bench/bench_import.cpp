// Importing freedoom2's demos (DEMO1 to DEMO4: 40 s to 137 s of play) through the engine that
// ./run.sh build makes: wall time (the engine's play, the trace's mapping, the world's loading),
// tics, log size, and the kills of the log beside the engine's count.
#include <benchmark/benchmark.h>

#include <sstream>
#include <string>

#include "importer/demo.h"
#include "importer/engine.h"
#include "importer/importer.h"
#include "log/writer.h"
#include "support/test_paths.h"
#include "world/wad.h"

namespace {

namespace importer = gamecomic::importer;
namespace world = gamecomic::world;

void BM_ImportDemo(benchmark::State& state, const char* lump) {
  const world::Wad wad = world::Wad::open(world::kFreedoom2Path);
  const auto bytes = wad.bytes(lump);
  const importer::Demo demo =
      importer::parseDemo(std::vector<uint8_t>(bytes.begin(), bytes.end()), lump);
  const auto engine = importer::findEngine(gamecomic::testing::program().parent_path());
  importer::ImportResult result;
  for (auto _ : state) {
    result = importer::importDemo(demo, wad, world::kFreedoom2Path, "freedoom2.wad", engine);
    benchmark::DoNotOptimize(result.session.ticks.size());
  }
  std::ostringstream out;
  gamecomic::writeSession(result.session, out);
  state.counters["tics"] = result.tics;
  state.counters["log_MB"] = static_cast<double>(out.str().size()) / 1e6;
  state.counters["kills_log"] = result.logKills.empty() ? 0 : result.logKills[0];
  state.counters["kills_engine"] = result.engine.empty() ? 0 : result.engine[0].kills;
}

BENCHMARK_CAPTURE(BM_ImportDemo, DEMO1, "DEMO1")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_ImportDemo, DEMO2, "DEMO2")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_ImportDemo, DEMO3, "DEMO3")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_ImportDemo, DEMO4, "DEMO4")->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
