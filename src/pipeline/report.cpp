#include "pipeline/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgcodecs.hpp>

#include "core/text.h"

namespace gamecomic::pipeline {
namespace {

double overlapArea(const Rect& a, const Rect& b) {
  const double w = std::min(a.right(), b.right()) - std::max(a.x, b.x);
  const double h = std::min(a.bottom(), b.bottom()) - std::max(a.y, b.y);
  return w > 0 && h > 0 ? w * h : 0;
}

// Pixels of entities inside a box of the mask.
double coveredPixels(const cv::Mat& mask, const Rect& box) {
  const int x0 = std::clamp(static_cast<int>(box.x), 0, mask.cols);
  const int y0 = std::clamp(static_cast<int>(box.y), 0, mask.rows);
  const int x1 = std::clamp(static_cast<int>(box.right()), 0, mask.cols);
  const int y1 = std::clamp(static_cast<int>(box.bottom()), 0, mask.rows);
  if (x1 <= x0 || y1 <= y0) return 0;
  return cv::countNonZero(mask(cv::Range(y0, y1), cv::Range(x0, x1)));
}

// The story panels laid out in the book, in reading order, each with its panel from the set
// (nullptr when the set lacks it).
std::vector<std::pair<const BookPanel*, const Panel*>> placedPanels(const Book& book,
                                                                    const PanelSet& panels) {
  std::map<std::string, const Panel*> byId;
  for (const Panel& panel : panels.panels) byId[panel.id] = &panel;
  std::vector<std::pair<const BookPanel*, const Panel*>> placed;
  for (const BookPage& page : book.pages) {
    for (const BookRow& row : page.rows) {
      for (const BookPanel& panel : row.panels) {
        const auto found = byId.find(panel.panel);
        placed.emplace_back(&panel, found == byId.end() ? nullptr : found->second);
      }
    }
  }
  return placed;
}

bool tells(const Panel& panel, const KeyBeat& beat, int tickrate) {
  if (beat.kind == "conversation") {
    return std::any_of(panel.balloons.begin(), panel.balloons.end(), [&](const Balloon& balloon) {
      return balloon.speaker == beat.player && !balloon.text.empty() &&
             beat.detail.find(balloon.text) != std::string::npos;
    });
  }
  if (std::abs(panel.tick - beat.tick) > tickrate) return false;
  const std::string& other =
      beat.with.empty() || beat.with == beat.player ? beat.player : beat.with;
  return std::any_of(panel.entities.begin(), panel.entities.end(),
                     [&](const PanelEntity& e) { return e.id == other; });
}

}  // namespace

BeatCoverage measureBeats(const std::vector<KeyBeat>& beats, const Book& book,
                          const PanelSet& panels, int tickrate) {
  const auto placed = placedPanels(book, panels);
  BeatCoverage coverage;
  for (const std::string& kind : keyBeatKinds()) coverage.byKind[kind];
  int killPanels = 0, killsShown = 0;
  for (const KeyBeat& beat : beats) {
    const bool shown = std::any_of(placed.begin(), placed.end(), [&](const auto& entry) {
      return entry.second && tells(*entry.second, beat, tickrate);
    });
    BeatCoverage::Count& count = coverage.byKind[beat.kind];
    ++count.beats;
    ++coverage.all.beats;
    count.shown += shown;
    coverage.all.shown += shown;
    coverage.shown.push_back(shown);
    if (beat.kind != "kill" || !shown) continue;
    ++killsShown;
    for (const auto& [place, panel] : placed)
      killPanels += panel && std::abs(panel->tick - beat.tick) < tickrate;
  }
  coverage.framesPerShownKill = killsShown ? static_cast<double>(killPanels) / killsShown : 0;
  int firstPanel = -1, lastPanel = -1;
  for (const auto& [place, panel] : placed) {
    if (!panel) continue;
    firstPanel = firstPanel < 0 ? panel->tick : std::min(firstPanel, panel->tick);
    lastPanel = std::max(lastPanel, panel->tick);
  }
  if (!beats.empty() && firstPanel >= 0) {
    const int first = beats.front().tick, last = beats.back().tick;
    const int covered = std::min(last, lastPanel) - std::max(first, firstPanel);
    coverage.spanCovered =
        last > first ? std::max(0.0, static_cast<double>(covered) / (last - first)) : 1.0;
  }
  return coverage;
}

BookFigures measureBook(const Book& book, const PanelSet& panels,
                        const std::filesystem::path& panelsDir, int frames) {
  BookFigures figures;
  figures.frames = frames;
  figures.pages = static_cast<int>(book.pages.size());

  int withMain = 0, mainSeen = 0;
  double balloonArea = 0, balloonCovered = 0;
  for (const Panel& panel : panels.panels) {
    if (!panel.mainEntity.empty()) {
      ++withMain;
      mainSeen += std::any_of(panel.entities.begin(), panel.entities.end(),
                              [&](const PanelEntity& e) { return e.id == panel.mainEntity; });
    }
    if (panel.balloons.empty() || panel.mask.empty()) continue;
    const cv::Mat mask = cv::imread((panelsDir / panel.mask).string(), cv::IMREAD_UNCHANGED);
    if (mask.empty()) continue;
    for (const Balloon& balloon : panel.balloons) {
      if (balloon.kind == BalloonKind::kSound) continue;  // sound effects belong over the action
      balloonArea += balloon.box.width * balloon.box.height;
      balloonCovered += coveredPixels(mask, balloon.box);
    }
  }
  int spoken = 0, speakerSeen = 0;
  double foreground = 0, kept = 0;
  for (const auto& [placed, panel] : placedPanels(book, panels)) {
    ++figures.panels;
    if (!panel) continue;
    figures.panelsWithNoEntity += panel->entities.empty();
    for (const Balloon& balloon : panel->balloons) {
      if (balloon.speaker.empty() || balloon.kind == BalloonKind::kCaption ||
          balloon.kind == BalloonKind::kSound)
        continue;
      ++spoken;
      speakerSeen += std::any_of(panel->entities.begin(), panel->entities.end(),
                                 [&](const PanelEntity& e) { return e.id == balloon.speaker; });
    }
    if (!panel || panel->foreground.empty()) continue;
    const Rect& box = panel->foreground;
    foreground += box.width * box.height;
    kept += overlapArea(box, placed->crop);
  }
  figures.mainVisibleShare = withMain ? static_cast<double>(mainSeen) / withMain : 1;
  figures.balloonOverForeground = balloonArea > 0 ? balloonCovered / balloonArea : 0;
  figures.foregroundLostToPruning = foreground > 0 ? 1 - kept / foreground : 0;
  figures.speakerInPictureShare = spoken ? static_cast<double>(speakerSeen) / spoken : 1;
  return figures;
}

std::string reportJson(const std::string& bookId, const Book& book, const BookFigures& figures,
                       const std::optional<BeatCoverage>& coverage) {
  std::string out = fmt::format(
      "{{\n  \"book\": {},\n  \"pov\": {},\n  \"level\": {},\n  \"frames\": {},\n  \"panels\": "
      "{},\n"
      "  \"pages\": {},\n  \"main_visible_share\": {:.4f},\n  \"balloon_over_foreground_share\": "
      "{:.4f},\n"
      "  \"foreground_lost_to_pruning_share\": {:.4f},\n  \"panels_with_no_entity\": {},\n"
      "  \"speaker_in_picture_share\": {:.4f}",
      jsonQuoted(bookId), jsonQuoted(book.pov), book.levelOfDetail, figures.frames, figures.panels,
      figures.pages, figures.mainVisibleShare, figures.balloonOverForeground,
      figures.foregroundLostToPruning, figures.panelsWithNoEntity, figures.speakerInPictureShare);
  if (coverage) {
    out += fmt::format(
        ",\n  \"truth\": {{\n    \"beats\": {},\n    \"shown\": {},\n    \"share\": {:.4f}",
        coverage->all.beats, coverage->all.shown, coverage->share());
    for (const auto& [kind, count] : coverage->byKind) {
      out += fmt::format(",\n    {}: {{\"beats\": {}, \"shown\": {}}}", jsonQuoted(kind),
                         count.beats, count.shown);
    }
    out +=
        fmt::format(",\n    \"frames_per_shown_kill\": {:.2f},\n    \"span_covered_share\": {:.4f}",
                    coverage->framesPerShownKill, coverage->spanCovered);
    if (coverage->shownAtNextLevel)
      out +=
          fmt::format(",\n    \"shown_at_next_level_share\": {:.4f}", *coverage->shownAtNextLevel);
    out += "\n  }";
  }
  return out + "\n}\n";
}

}  // namespace gamecomic::pipeline
