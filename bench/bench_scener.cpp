// The scener's figures (paper §9: 392 s for the interaction script of a 5574-tick log, then 3 s
// per point of view): the interaction script of a generated log after parsing, one more point of
// view from the cache file, and how both grow when the ticks or the entities double.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "core/atomic_file.h"
#include "core/hash.h"
#include "log/writer.h"
#include "scener/scener.h"
#include "scener/script_cache.h"
#include "support/synthetic_log.h"

namespace {

using namespace gamecomic;
using namespace gamecomic::scener;

struct Fixture {
  Session session;
  std::string logBytes;
  std::filesystem::path cacheDir;  // a cache of its own, removed at exit

  Fixture() = default;
  Fixture(const Fixture&) = delete;
  Fixture& operator=(const Fixture&) = delete;
  ~Fixture() {
    std::error_code ignored;
    if (!cacheDir.empty()) std::filesystem::remove_all(cacheDir, ignored);
  }
};

// One generated session (and its log bytes) per size, made once. The generator keeps every
// session in the same square, so more entities are more crowded; with sameDensity the square
// grows with the entities (positions scaled by sqrt(entities / 100)), so that the number of
// near pairs per entity stays the same.
const Fixture& fixture(int ticks, int entities, bool sameDensity = false) {
  static std::map<std::tuple<int, int, bool>, Fixture> made;
  auto [found, inserted] = made.try_emplace({ticks, entities, sameDensity});
  if (inserted) {
    Fixture& fixture = found->second;
    fixture.session = testing::makeSyntheticSession(
        {.ticks = ticks, .entities = entities, .zones = 12, .seed = 1});
    if (sameDensity) {
      const double spread = std::sqrt(entities / 100.0);
      for (Entity& entity : fixture.session.entities) {
        entity.initial.x *= spread;
        entity.initial.y *= spread;
      }
      for (Tick& tick : fixture.session.ticks) {
        for (Change& change : tick.changes) {
          change.values.x *= spread;
          change.values.y *= spread;
        }
      }
    }
    std::ostringstream out;
    writeSession(fixture.session, out);
    fixture.logBytes = out.str();
    fixture.cacheDir = std::filesystem::temp_directory_path() /
                       ("gamecomic-bench-scener-" + std::to_string(ticks) + "x" +
                        std::to_string(entities) + (sameDensity ? "-spread" : ""));
    std::filesystem::remove_all(fixture.cacheDir);
    std::filesystem::create_directories(fixture.cacheDir);
  }
  return found->second;
}

void sizeCounters(benchmark::State& state, const Fixture& fixture) {
  state.counters["ticks"] = fixture.session.lastTick();
  state.counters["entities"] = static_cast<double>(fixture.session.entities.size());
  state.counters["same_density"] = state.range(2);
  state.counters["log_MB"] = static_cast<double>(fixture.logBytes.size()) / 1e6;
  // Cost per tick and entity: flat when the cost is linear in ticks x entities.
  state.counters["ns_per_tick_entity"] = benchmark::Counter(
      static_cast<double>(fixture.session.lastTick()) *
          static_cast<double>(fixture.session.entities.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert,
      benchmark::Counter::kIs1000);
}

// The interaction script (all iHoods of all entities) of a parsed session.
void BM_InteractionScript(benchmark::State& state) {
  const Fixture& fixture = ::fixture(static_cast<int>(state.range(0)),
                                     static_cast<int>(state.range(1)), state.range(2) != 0);
  const Profile profile = defaultProfile();
  size_t intervals = 0;
  for (auto _ : state) {
    const InteractionScript script = buildInteractionScript(fixture.session, profile, 1);
    intervals = script.interactions.size();
    benchmark::DoNotOptimize(intervals);
  }
  sizeCounters(state, fixture);
  state.counters["intervals"] = static_cast<double>(intervals);
  state.counters["script_KB"] =
      static_cast<double>(
          encodeScript(buildInteractionScript(fixture.session, profile, 1)).size()) /
      1e3;
}
BENCHMARK(BM_InteractionScript)
    ->Args({5574, 100, 0})
    ->Args({11148, 100, 0})
    ->Args({5574, 200, 0})
    ->Args({5574, 200, 1})
    ->Unit(benchmark::kMillisecond);

// One more point of view of a log whose script is cached: the cache key (a hash of the log's
// bytes), reading and checking the cache file, then l, s, h, scenes, events and the sync states.
void BM_AnotherPointOfView(benchmark::State& state) {
  const Fixture& fixture = ::fixture(static_cast<int>(state.range(0)),
                                     static_cast<int>(state.range(1)), state.range(2) != 0);
  const Profile profile = defaultProfile();
  const CacheOptions cache{fixture.cacheDir};
  obtainInteractionScript(fixture.session, ContentHash().add(fixture.logBytes).value(), profile,
                          cache);  // fills the cache
  size_t scenes = 0;
  bool allFromCache = true;
  for (auto _ : state) {
    const ScriptResult script = obtainInteractionScript(
        fixture.session, ContentHash().add(fixture.logBytes).value(), profile, cache);
    allFromCache = allFromCache && script.fromCache;
    const ScenedStory story = sceneStory(fixture.session, script.script, profile, {.pov = "blue"});
    scenes = story.scenes.size();
    benchmark::DoNotOptimize(scenes);
  }
  if (!allFromCache) state.SkipWithError("the script did not come from the cache");
  sizeCounters(state, fixture);
  state.counters["scenes"] = static_cast<double>(scenes);
}
BENCHMARK(BM_AnotherPointOfView)
    ->Args({5574, 100, 0})
    ->Args({11148, 100, 0})
    ->Args({5574, 200, 0})
    ->Args({5574, 200, 1})
    ->Unit(benchmark::kMillisecond);

// The parts of one more point of view: the cache key (a hash of all the log's bytes) ...
void BM_ScriptKey(benchmark::State& state) {
  const Fixture& fixture = ::fixture(5574, 100);
  const Profile profile = defaultProfile();
  for (auto _ : state)
    benchmark::DoNotOptimize(scriptKey(ContentHash().add(fixture.logBytes).value(), profile));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * fixture.logBytes.size()));
}
BENCHMARK(BM_ScriptKey)->Unit(benchmark::kMillisecond);

// ... and reading and checking the cache file.
void BM_DecodeCachedScript(benchmark::State& state) {
  const Fixture& fixture = ::fixture(5574, 100);
  const std::string bytes =
      encodeScript(buildInteractionScript(fixture.session, defaultProfile(), 7));
  for (auto _ : state) benchmark::DoNotOptimize(decodeScript(bytes, 7));
  state.counters["script_KB"] = static_cast<double>(bytes.size()) / 1e3;
}
BENCHMARK(BM_DecodeCachedScript)->Unit(benchmark::kMillisecond);

// The point-of-view work alone, from a script in memory (what `gamecomic book` pays per pov).
void BM_SceneStoryFromScript(benchmark::State& state) {
  const Fixture& fixture =
      ::fixture(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const Profile profile = defaultProfile();
  const InteractionScript script = buildInteractionScript(fixture.session, profile, 1);
  for (auto _ : state) {
    const ScenedStory story = sceneStory(fixture.session, script, profile, {.pov = "blue"});
    benchmark::DoNotOptimize(story.scenes.size());
  }
  sizeCounters(state, fixture);
}
BENCHMARK(BM_SceneStoryFromScript)->Args({5574, 100, 0})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
