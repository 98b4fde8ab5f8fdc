// The renderer's figures: a 1024x768 frame with every buffer (target <= 50 ms on llvmpipe)
// and a 160x120 id-only frame for the camera solver (target <= 5 ms), from the first player
// start of freedoom2 MAP01 with the map's things as sprites. Also the per-map set-up (scene
// conversion and upload) for the largest map, freedoom2 MAP12.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "render/gl_context.h"
#include "render/renderer.h"
#include "render/world_scene.h"
#include "world/world.h"

namespace {

using namespace gamecomic;

constexpr const char* kWad = "/usr/share/games/doom/freedoom2.wad";

struct Setup {
  world::World world;
  render::RenderScene scene;
  std::vector<render::SpriteInstance> sprites;
  Camera camera;
};

render::GlContext& context() {
  static render::GlContext instance;
  return instance;
}

const Setup& setup(const char* map) {
  static std::map<std::string, std::unique_ptr<Setup>> cache;
  auto& slot = cache[map];
  if (!slot) {
    slot = std::make_unique<Setup>();
    slot->world = world::loadWorld(kWad, map);
    slot->scene = render::sceneFromWorld(slot->world);
    slot->sprites = render::mapThingSprites(slot->world);
    for (const world::Thing& thing : slot->world.map.things) {
      if (thing.type == 1) {
        const double floor = slot->world.spatial.floorAt({thing.x, thing.y}).value_or(0.0);
        slot->camera = firstPersonCamera({thing.x, thing.y, floor}, thing.angle);
      }
    }
  }
  return *slot;
}

void frame(benchmark::State& state, const char* map, FrameRequest request) {
  if (!std::filesystem::exists(kWad)) {
    state.SkipWithError("freedoom2.wad is not installed");
    return;
  }
  const Setup& s = setup(map);
  render::Renderer renderer(context(), s.scene);
  FrameBuffers out;
  renderer.render(s.camera, s.sprites, request, out);  // warm: targets and sprite atlas
  for (auto _ : state) {
    renderer.render(s.camera, s.sprites, request, out);
    benchmark::DoNotOptimize(out.color.data());
  }
  state.counters["pixels"] = static_cast<double>(out.pixelCount());
}

void BM_FullFrame1024x768(benchmark::State& state) {
  frame(state, "MAP01", {1024, 768, kAllBuffers, Antialiasing::kEdges});
}
void BM_FullFrame1024x768_NoAntialiasing(benchmark::State& state) {
  frame(state, "MAP01", {1024, 768, kAllBuffers, Antialiasing::kNone});
}
void BM_FullFrame1024x768_Multisample(benchmark::State& state) {
  frame(state, "MAP01", {1024, 768, kAllBuffers, Antialiasing::kMultisample});
}
void BM_IdFrame160x120(benchmark::State& state) { frame(state, "MAP01", {160, 120, kIdBuffer}); }
void BM_FullFrame1024x768_MAP12(benchmark::State& state) {
  frame(state, "MAP12", {1024, 768, kAllBuffers, Antialiasing::kEdges});
}
void BM_IdFrame160x120_MAP12(benchmark::State& state) {
  frame(state, "MAP12", {160, 120, kIdBuffer});
}

void BM_SceneUpload_MAP12(benchmark::State& state) {
  if (!std::filesystem::exists(kWad)) {
    state.SkipWithError("freedoom2.wad is not installed");
    return;
  }
  const Setup& s = setup("MAP12");
  for (auto _ : state) {
    const render::RenderScene scene = render::sceneFromWorld(s.world);
    render::Renderer renderer(context(), scene);
    benchmark::DoNotOptimize(&renderer);
  }
}

BENCHMARK(BM_FullFrame1024x768)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FullFrame1024x768_NoAntialiasing)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FullFrame1024x768_Multisample)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_IdFrame160x120)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FullFrame1024x768_MAP12)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_IdFrame160x120_MAP12)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SceneUpload_MAP12)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
