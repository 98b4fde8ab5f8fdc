// Stylizing one 1024x768 panel on one core, per style, next to OpenCV's own stylization filter
// on the same image; and lettering it. The targets: cartoon <= 0.2 s, focus <= 0.1 s;
// OpenCV's stylization about 1.1 s here; the paper took 150 s (cartoon) and 90 s (focus).
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include "lettering/letterer.h"
#include "lettering/panel_entities.h"
#include "stylize/stylize.h"
#include "stylize/synthetic_frame.h"

namespace {

using namespace gamecomic;

const FrameBuffers& panelBuffers() {
  static const FrameBuffers buffers = testing::syntheticFrame(1024, 768);
  return buffers;
}

// The same room as a dark map shows it, every colour an eighth as bright: the stylizer lifts it.
const FrameBuffers& darkPanelBuffers() {
  static const FrameBuffers buffers = [] {
    FrameBuffers dark = panelBuffers();
    for (size_t i = 0; i < dark.color.size(); ++i)
      if (i % 4 != 3) dark.color[i] = static_cast<uint8_t>(dark.color[i] / 8);
    return dark;
  }();
  return buffers;
}

void stylizeWith(benchmark::State& state, stylize::Style style, const char* paper,
                 const FrameBuffers& buffers = panelBuffers()) {
  stylize::StylizeOptions options;
  options.style = style;
  for (auto _ : state) {
    cv::Mat panel = stylize::stylizePanel(buffers, options);
    benchmark::DoNotOptimize(panel.data);
  }
  state.SetLabel(paper);
}

void BM_StylizeCartoon(benchmark::State& state) {
  stylizeWith(state, stylize::Style::kCartoon, "target 0.2 s; paper 150 s");
}
void BM_StylizeCartoonDark(benchmark::State& state) {
  stylizeWith(state, stylize::Style::kCartoon, "a dark room, lifted; target 0.2 s",
              darkPanelBuffers());
}
void BM_StylizeFocus(benchmark::State& state) {
  stylizeWith(state, stylize::Style::kFocus, "target 0.1 s; paper 90 s");
}

void BM_OpenCvStylization(benchmark::State& state) {
  const cv::Mat color = stylize::colorImage(panelBuffers());
  for (auto _ : state) {
    cv::Mat out;
    cv::stylization(color, out);
    benchmark::DoNotOptimize(out.data);
  }
  state.SetLabel("cv::stylization, same image");
}

void BM_OpenCvMeanShiftFullResolution(benchmark::State& state) {
  const cv::Mat color = stylize::colorImage(panelBuffers());
  for (auto _ : state) {
    cv::Mat out;
    cv::pyrMeanShiftFiltering(color, out, 10, 30, 1);
    benchmark::DoNotOptimize(out.data);
  }
  state.SetLabel("cv::pyrMeanShiftFiltering, 1 level, full size");
}

// Lettering one panel of a conversation: sizing with Pango and placing three balloons.
void BM_LetterPanel(benchmark::State& state) {
  const lettering::PanelForeground foreground =
      lettering::findPanelForeground(panelBuffers(), {"green", "blue", "imp"});
  lettering::PanelView view;
  view.width = panelBuffers().width;
  view.height = panelBuffers().height;
  view.foreground = foreground.mask;
  view.entities = foreground.entities;
  const std::vector<lettering::Utterance> said = {
      {BalloonKind::kCaption, "", "Meanwhile, in the courtyard"},
      {BalloonKind::kSpeech, "green", "Cover me, I am going in!"},
      {BalloonKind::kSpeech, "blue", "Go! I have got your back."}};
  lettering::Letterer letterer{lettering::LetteringOptions{}};
  for (auto _ : state) {
    lettering::LetteredPanel lettered = letterer.letterPanel(view, said);
    benchmark::DoNotOptimize(lettered.balloons.data());
  }
  state.SetLabel("3 balloons, 1024x768");
}

}  // namespace

BENCHMARK(BM_LetterPanel)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StylizeCartoon)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_StylizeCartoonDark)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_StylizeFocus)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_OpenCvStylization)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_OpenCvMeanShiftFullResolution)->Unit(benchmark::kMillisecond)->Iterations(3);

int main(int argc, char** argv) {
  // The targets are for one core.
  cv::setNumThreads(1);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
