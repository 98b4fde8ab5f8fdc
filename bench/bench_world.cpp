// The world stage's figures: loading the largest Freedoom map (freedoom2 MAP12, 10,884
// linedefs) and building its textures, mesh, zones and navigation graph.
#include <benchmark/benchmark.h>

#include "world/world.h"

namespace {

using namespace gamecomic::world;

const Wad& freedoom2() {
  static const Wad wad = Wad::open(kFreedoom2Path);
  return wad;
}

void BM_ReadWad(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(Wad::open(kFreedoom2Path).lumpCount());
}

void BM_LoadMap12(benchmark::State& state) {
  const Wad& wad = freedoom2();
  for (auto _ : state) benchmark::DoNotOptimize(readMap(wad, "MAP12").linedefs.size());
}

void BM_Textures(benchmark::State& state) {
  const Wad& wad = freedoom2();
  const Map map = readMap(wad, "MAP12");
  for (auto _ : state) benchmark::DoNotOptimize(loadTextures(wad, map).textures.size());
}

void BM_MeshMap12(benchmark::State& state) {
  const Wad& wad = freedoom2();
  const Map map = readMap(wad, "MAP12");
  const TextureSet textures = loadTextures(wad, map);
  for (auto _ : state) benchmark::DoNotOptimize(buildMesh(map, textures).indices.size());
  state.counters["triangles"] = static_cast<double>(buildMesh(map, textures).indices.size() / 3);
}

void BM_ZonesMap12(benchmark::State& state) {
  const Map map = readMap(freedoom2(), "MAP12");
  const auto motions = sectorMotions(map);
  for (auto _ : state) benchmark::DoNotOptimize(buildZones(map, motions).zones.size());
  state.counters["zones"] = static_cast<double>(buildZones(map, motions).zones.size());
}

void BM_NavMap12(benchmark::State& state) {
  const Map map = readMap(freedoom2(), "MAP12");
  const auto motions = sectorMotions(map);
  for (auto _ : state) benchmark::DoNotOptimize(buildNavGraph(map, motions).nodes.size());
  state.counters["nodes"] = static_cast<double>(buildNavGraph(map, motions).nodes.size());
}

// Map lumps + mesh: the figure the design asks for.
void BM_LoadAndMeshMap12(benchmark::State& state) {
  const Wad& wad = freedoom2();
  for (auto _ : state) {
    const Map map = readMap(wad, "MAP12");
    benchmark::DoNotOptimize(buildMesh(map, loadTextures(wad, map)).indices.size());
  }
}

// Everything loadWorld does, from the file on disk.
void BM_LoadWorldMap12(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(
        loadWorld(std::filesystem::path(kFreedoom2Path), "MAP12").nav.nodes.size());
}

BENCHMARK(BM_ReadWad)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadMap12)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Textures)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MeshMap12)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ZonesMap12)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NavMap12)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadAndMeshMap12)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadWorldMap12)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
