// The director's figures: directing a story at each level of detail (idioms only, no cameras),
// and the camera solver per frame (18 candidates, each a 160x120 id render) on a simulated
// session of Freedoom's MAP01.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "director/camera_solver.h"
#include "director/director.h"
#include "render/gl_context.h"
#include "render/session_views.h"
#include "scener/profile.h"
#include "scener/scener.h"
#include "scener/script_cache.h"
#include "sim/scenario.h"
#include "sim/simulator.h"
#include "world/world.h"

namespace {

using namespace gamecomic;

const std::filesystem::path kFreedoom2 = "/usr/share/games/doom/freedoom2.wad";

struct Setup {
  world::World world;
  Session session;
  scener::ScenedStory story;
};

// A 120-second cooperative session of green and blue on MAP01, seen by green; made once.
const Setup* setup() {
  static std::unique_ptr<Setup> made = [] {
    std::unique_ptr<Setup> s;
    if (!std::filesystem::exists(kFreedoom2)) return s;
    s = std::make_unique<Setup>();
    s->world = world::loadWorld(kFreedoom2, "MAP01");
    sim::Scenario scenario;
    scenario.map = "MAP01";
    scenario.seconds = 120;
    scenario.seed = 5;
    scenario.players = sim::defaultPlayers({"green", "blue"});
    s->session = sim::simulate(scenario, s->world, "freedoom2.wad").session;
    const scener::Profile profile = scener::defaultProfile();
    const scener::ScriptResult script = scener::obtainInteractionScript(s->session, 1, profile, {});
    scener::ScenerConfig config;
    config.pov = "green";
    s->story = scener::sceneStory(s->session, script.script, profile, config);
    return s;
  }();
  return made.get();
}

void BM_DirectStory(benchmark::State& state) {
  const Setup* s = setup();
  if (!s) {
    state.SkipWithError("freedoom2.wad is not installed");
    return;
  }
  director::DirectorConfig config;
  config.level = static_cast<int>(state.range(0));
  size_t frames = 0;
  for (auto _ : state) {
    const director::DirectingScript script = director::directStory(s->story, s->session, config);
    frames = script.frameCount();
    benchmark::DoNotOptimize(frames);
  }
  state.counters["frames"] = static_cast<double>(frames);
}
BENCHMARK(BM_DirectStory)->DenseRange(1, 4)->Unit(benchmark::kMillisecond);

// Every frame of the level 4 script, solved in order; the time per iteration is per frame.
void BM_SolveCameras(benchmark::State& state) {
  const Setup* s = setup();
  if (!s) {
    state.SkipWithError("freedoom2.wad is not installed");
    return;
  }
  director::DirectorConfig config;
  config.level = 4;
  director::DirectingScript script = director::directStory(s->story, s->session, config);
  static render::GlContext context;
  render::SessionViews views(s->world, s->session, context);
  director::CameraSolver solver(s->world, s->session, views);
  size_t seen = 0, framed = 0;
  for (auto _ : state) {
    director::solveCameras(script, solver);
    seen = framed = 0;
    for (const director::SceneDirective& scene : script.scenes) {
      for (const director::FrameDirective& frame : scene.frames) {
        if (frame.main.empty() || frame.shot == director::Shot::kFirstPerson) continue;
        ++framed;
        seen += frame.camera->mainPixels > 0;
      }
    }
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * script.frameCount()));
  state.counters["frames"] = static_cast<double>(script.frameCount());
  state.counters["main_seen_share"] = framed ? static_cast<double>(seen) / framed : 0;
}
BENCHMARK(BM_SolveCameras)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
