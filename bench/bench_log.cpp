// Parsing, indexing and random-access state queries on a generated log the size of the paper's
// session (5574 ticks, 100 entities). Prints MB/s for parsing next to tinyxml2's own
// parse-and-walk of the same bytes, and the cost of one state query.
#include <benchmark/benchmark.h>
#include <tinyxml2.h>

#include <sstream>

#include "core/random.h"
#include "log/reader.h"
#include "log/replay.h"
#include "log/writer.h"
#include "support/synthetic_log.h"

namespace {

const std::string& paperSizedLog() {
  static const std::string text = [] {
    std::ostringstream out;
    gamecomic::writeSession(gamecomic::testing::makeSyntheticSession({}), out);
    return out.str();
  }();
  return text;
}

void countElements(const tinyxml2::XMLElement* element, long& count) {
  for (; element; element = element->NextSiblingElement()) {
    ++count;
    for (const auto* a = element->FirstAttribute(); a; a = a->Next())
      benchmark::DoNotOptimize(a->Value());
    countElements(element->FirstChildElement(), count);
  }
}

void BM_Tinyxml2ParseAndWalk(benchmark::State& state) {
  const std::string& text = paperSizedLog();
  for (auto _ : state) {
    tinyxml2::XMLDocument document;
    document.Parse(text.data(), text.size());
    long count = 0;
    countElements(document.RootElement(), count);
    benchmark::DoNotOptimize(count);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
  state.counters["MB"] = static_cast<double>(text.size()) / 1e6;
}
BENCHMARK(BM_Tinyxml2ParseAndWalk)->Unit(benchmark::kMillisecond);

void BM_ParseSession(benchmark::State& state) {
  const std::string& text = paperSizedLog();
  for (auto _ : state) {
    auto session = gamecomic::parseSession(text, "bench.xml");
    benchmark::DoNotOptimize(session.ticks.size());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_ParseSession)->Unit(benchmark::kMillisecond);

void BM_IndexKeyframes(benchmark::State& state) {
  const auto session = gamecomic::parseSession(paperSizedLog(), "bench.xml");
  for (auto _ : state) {
    gamecomic::Replay replay(session);
    benchmark::DoNotOptimize(&replay);
  }
}
BENCHMARK(BM_IndexKeyframes)->Unit(benchmark::kMillisecond);

void BM_StateAtRandomTick(benchmark::State& state) {
  const auto session = gamecomic::parseSession(paperSizedLog(), "bench.xml");
  const gamecomic::Replay replay(session);
  gamecomic::Rng rng(1);
  std::vector<gamecomic::EntityState> out;
  for (auto _ : state) {
    replay.stateAt(static_cast<int>(rng.uniformInt(0, session.lastTick())), out);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_StateAtRandomTick)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
