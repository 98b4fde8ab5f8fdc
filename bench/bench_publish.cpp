// Layout and publishing of a 40-page book (the design's target: every format in at most 5 s),
// on panels drawn for the benchmark, and each format alone.
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "core/style_sheet.h"
#include "layout/layout.h"
#include "layout/synthetic_panels.h"
#include "publish/publish.h"
#include "support/test_paths.h"

namespace gamecomic {
namespace {

constexpr int kPages = 40;

struct Fixture {
  std::filesystem::path root;
  PanelSet panels;
};

// Enough panels for kPages story pages in the classic style (about 8 a page, with room to spare),
// drawn once.
const Fixture& fixture() {
  static const Fixture built = [] {
    Fixture f;
    f.root = testing::scratchDir("bench-publish");
    f.panels = testing::makeSyntheticPanels(
        f.root / "panels", {.panels = 11 * kPages, .scenes = 12, .width = 800, .height = 600});
    return f;
  }();
  return built;
}

Book layoutFor(const StyleSheet& sheet, const PanelSet& panels) {
  return layout::layoutBook(panels, layout::readLayoutStyle(sheet), 1);
}

void publishOnce(benchmark::State& state, const std::string& styleName,
                 std::vector<std::string> formats) {
  const Fixture& f = fixture();
  const auto styles = testing::sourceDir() / "styles";
  const auto templates = testing::sourceDir() / "templates" / "html";
  size_t pages = 0;
  double pdfBytes = 0;
  for (auto _ : state) {
    const StyleSheet sheet = StyleSheet::load(styleName, {styles});
    Book book = layoutFor(sheet, f.panels);
    // Stop at kPages pages, so every style publishes a book of the same length.
    if (book.pages.size() > size_t(kPages)) book.pages.resize(kPages);
    pages = book.pages.size();
    publish::PublishOptions options;
    options.formats = formats;
    options.outDir = f.root / ("out-" + styleName);
    options.bookId = "bench";
    options.templatesDir = templates;
    options.sourceDateEpoch = 0;
    const auto done = publish::publishBook(book, f.panels, f.root / "panels",
                                           publish::readPublishStyle(sheet), options);
    if (std::find(formats.begin(), formats.end(), "html") != formats.end()) {
      publish::writeGallery({done}, publish::readPublishStyle(sheet), templates, options.outDir);
    }
    benchmark::DoNotOptimize(done.files.size());
    if (!done.pdf.empty())
      pdfBytes = static_cast<double>(std::filesystem::file_size(options.outDir / done.pdf));
  }
  state.counters["pages"] = static_cast<double>(pages);
  if (pdfBytes > 0)
    state.counters["pdf_kB_per_page"] = pdfBytes / 1000 / static_cast<double>(pages);
  state.counters["s_per_page"] =
      benchmark::Counter(static_cast<double>(pages), benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}

void BM_LayoutOnly(benchmark::State& state) {
  const Fixture& f = fixture();
  const StyleSheet sheet = StyleSheet::load("classic", {testing::sourceDir() / "styles"});
  const auto style = layout::readLayoutStyle(sheet);
  size_t pages = 0;
  for (auto _ : state) {
    const Book book = layout::layoutBook(f.panels, style, 1);
    pages = book.pages.size();
    benchmark::DoNotOptimize(pages);
  }
  state.counters["panels"] = static_cast<double>(f.panels.panels.size());
  state.counters["pages"] = static_cast<double>(pages);
}

// The peak memory of publishing a book of state.range(0) pages, the HTML reader alone: the
// classic book's pages again and again, published in a child process so its peak is its own.
// Memory bounded by a page keeps the peak flat as the book grows.
void BM_PublishPeakMemory(benchmark::State& state) {
  const Fixture& f = fixture();
  const auto styles = testing::sourceDir() / "styles";
  const auto templates = testing::sourceDir() / "templates" / "html";
  const size_t wanted = static_cast<size_t>(state.range(0));
  double peakMb = 0;
  for (auto _ : state) {
    const StyleSheet sheet = StyleSheet::load("classic", {styles});
    Book book = layoutFor(sheet, f.panels);
    const std::vector<BookPage> story(book.pages.begin() + 1, book.pages.end());
    while (book.pages.size() < wanted)
      book.pages.push_back(story[(book.pages.size() - 1) % story.size()]);
    book.pages.resize(wanted);
    int number = 0;
    for (BookPage& page : book.pages) {
      if (page.kind != PageKind::kStory) continue;
      page.number = ++number;
      page.label = std::to_string(number);
      page.scenesStarting.clear();
    }
    const pid_t child = fork();
    if (child == 0) {
      publish::PublishOptions options;
      options.formats = {"html"};
      options.outDir = f.root / "out-memory";
      options.bookId = "memory";
      options.templatesDir = templates;
      options.sourceDateEpoch = 0;
      options.showProgress = false;
      publish::publishBook(book, f.panels, f.root / "panels", publish::readPublishStyle(sheet),
                           options);
      _exit(0);
    }
    int status = 0;
    struct rusage usage {};
    if (child < 0 || wait4(child, &status, 0, &usage) != child || status != 0) {
      state.SkipWithError("the publishing child failed");
      return;
    }
    peakMb = static_cast<double>(usage.ru_maxrss) / 1024;  // Linux gives kilobytes
  }
  state.counters["pages"] = static_cast<double>(wanted);
  state.counters["peak_MB"] = peakMb;
}

void BM_PublishEveryFormat(benchmark::State& state, const char* style) {
  publishOnce(state, style, {"pdf", "svg", "png", "html", "cbz"});
}

void BM_PublishOneFormat(benchmark::State& state, const char* format) {
  publishOnce(state, "classic", {format});
}

}  // namespace

BENCHMARK(BM_LayoutOnly)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PublishEveryFormat, classic, "classic")
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_PublishEveryFormat, a4, "a4")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_PublishEveryFormat, web, "web")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_PublishEveryFormat, manga, "manga")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_PublishEveryFormat, pod, "pod")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_PublishOneFormat, pdf, "pdf")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_PublishOneFormat, svg, "svg")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_PublishOneFormat, png, "png")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_PublishOneFormat, html, "html")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_PublishOneFormat, cbz, "cbz")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_PublishPeakMemory)->Arg(40)->Arg(200)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace gamecomic

BENCHMARK_MAIN();
