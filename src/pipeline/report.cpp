#include "pipeline/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <unordered_map>

#include "core/text.h"
#include "log/player_colors.h"
#include "stylize/stylize.h"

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

bool hasEntity(const Panel& panel, const std::string& id) {
  return std::any_of(panel.entities.begin(), panel.entities.end(),
                     [&](const PanelEntity& e) { return e.id == id; });
}

// The whole pixels of a picture width x height that a crop shows.
cv::Rect pixelsShown(const Rect& crop, int width, int height) {
  const int x0 = std::clamp(static_cast<int>(std::lround(crop.x)), 0, width);
  const int y0 = std::clamp(static_cast<int>(std::lround(crop.y)), 0, height);
  const int x1 = std::clamp(static_cast<int>(std::lround(crop.right())), 0, width);
  const int y1 = std::clamp(static_cast<int>(std::lround(crop.bottom())), 0, height);
  return cv::Rect(x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0));
}

// Whether a colour's HSV hue lies within 35 degrees of hue, with a saturation of 0.15 or more.
bool inHue(const cv::Vec3b& bgr, double hue) {
  const int b = bgr[0], g = bgr[1], r = bgr[2];
  const int high = std::max({r, g, b}), low = std::min({r, g, b});
  if (high == 0 || high - low < 0.15 * high) return false;
  const double range = high - low;
  const double h = high == r   ? 60 * std::fmod((g - b) / range + 6, 6.0)
                   : high == g ? 60 * ((b - r) / range + 2)
                               : 60 * ((r - g) / range + 4);
  const double distance = std::fabs(h - hue);
  return std::min(distance, 360 - distance) <= 35;
}

double median(std::vector<double> values) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const size_t middle = values.size() / 2;
  return values.size() % 2 ? values[middle] : (values[middle - 1] + values[middle]) / 2;
}

// A panel whose description says its main entity fires, as the director words a shot.
bool showsShot(const BookPanel& placed) {
  return placed.description.find(" fires the ") != std::string::npos;
}

// What the report counts in the laid-out pictures, each within its crop: the dark ones, and the
// players' pixels in the hue of their colours.
class PictureMeasures {
 public:
  explicit PictureMeasures(const std::vector<ReportPlayer>& players) {
    for (const ReportPlayer& player : players) {
      const std::optional<PlayerColor> color = playerColorNamed(player.color);
      if (!color || !playerColorInfo(*color).hue || player.maskId <= 0) continue;
      playerOfMaskId_[player.maskId] = players_.size();
      players_.push_back({player.id, *playerColorInfo(*color).hue});
    }
  }

  void add(const Panel& panel, const Rect& crop, const std::filesystem::path& panelsDir) {
    if (panel.image.empty()) return;
    const cv::Mat image = cv::imread((panelsDir / panel.image).string(), cv::IMREAD_COLOR);
    const cv::Rect shown = pixelsShown(crop, image.cols, image.rows);
    if (image.empty() || shown.empty()) return;
    ++pictures_;
    darkPictures_ += stylize::meanLuminance(image(shown)) < 0.18;
    if (players_.empty() || panel.mask.empty()) return;
    const cv::Mat mask = cv::imread((panelsDir / panel.mask).string(), cv::IMREAD_UNCHANGED);
    if (mask.size() != image.size() || mask.type() != CV_16U) return;
    for (int y = shown.y; y < shown.y + shown.height; ++y) {
      const uint16_t* ids = mask.ptr<uint16_t>(y);
      const cv::Vec3b* colors = image.ptr<cv::Vec3b>(y);
      for (int x = shown.x; x < shown.x + shown.width; ++x) {
        if (ids[x] == 0) continue;
        const auto found = playerOfMaskId_.find(ids[x]);
        if (found == playerOfMaskId_.end()) continue;
        Player& player = players_[found->second];
        ++player.pixels;
        player.inHue += inHue(colors[x], player.hue);
      }
    }
  }

  double darkShare() const {
    return pictures_ ? static_cast<double>(darkPictures_) / pictures_ : 0;
  }
  std::map<std::string, double> hueShares() const {
    std::map<std::string, double> shares;
    for (const Player& player : players_) {
      if (player.pixels > 0)
        shares[player.id] = static_cast<double>(player.inHue) / static_cast<double>(player.pixels);
    }
    return shares;
  }

 private:
  struct Player {
    std::string id;
    double hue = 0;
    long long pixels = 0, inHue = 0;
  };
  std::vector<Player> players_;  // those whose colour has a hue
  std::unordered_map<int, size_t> playerOfMaskId_;
  int pictures_ = 0, darkPictures_ = 0;
};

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
  return hasEntity(panel, other);
}

// A panel of a kill's shot: in the 1.5 s before it, with the killer and the victim.
bool showsShotOf(const Panel& panel, const KeyBeat& kill, int tickrate) {
  return panel.tick < kill.tick && panel.tick >= kill.tick - 1.5 * tickrate &&
         hasEntity(panel, kill.player) && hasEntity(panel, kill.with);
}

// The share of the live area a story page's panels and the gutters between them cover.
double pageFill(const BookPage& page, const Book& book) {
  const Rect& live = book.geometry.live;
  const double half = book.gutter / 2;
  double covered = 0;
  for (const BookRow& row : page.rows) {
    for (const BookPanel& panel : row.panels) {
      const Rect& r = panel.rect;
      const double x0 = std::max(live.x, r.x - half), x1 = std::min(live.right(), r.right() + half);
      const double y0 = std::max(live.y, r.y - half),
                   y1 = std::min(live.bottom(), r.bottom() + half);
      covered += std::max(0.0, x1 - x0) * std::max(0.0, y1 - y0);
    }
  }
  return live.width * live.height > 0 ? covered / (live.width * live.height) : 0;
}

bool twoSizes(const BookPage& page) {
  std::vector<const Rect*> rects;
  for (const BookRow& row : page.rows)
    for (const BookPanel& panel : row.panels) rects.push_back(&panel.rect);
  auto near = [](double a, double b) { return std::abs(a - b) <= 0.1 * std::max(a, b); };
  return std::any_of(rects.begin(), rects.end(), [&](const Rect* r) {
    return !near(r->width, rects.front()->width) || !near(r->height, rects.front()->height);
  });
}

void measurePages(const Book& book, const PanelSet& panels, BookFigures& figures) {
  std::vector<const BookPage*> story;
  for (const BookPage& page : book.pages)
    if (page.kind == PageKind::kStory) story.push_back(&page);
  if (story.empty()) return;
  for (size_t i = 0; i + 1 < story.size(); ++i)
    figures.storyPageFillLeast = std::min(figures.storyPageFillLeast, pageFill(*story[i], book));
  figures.lastPageFill = pageFill(*story.back(), book);
  figures.pagesWithTwoSizesShare =
      static_cast<double>(std::count_if(story.begin(), story.end(),
                                        [](const BookPage* page) { return twoSizes(*page); })) /
      static_cast<double>(story.size());
  const std::string* previous = nullptr;
  for (const auto& [placed, panel] : placedPanels(book, panels)) {
    if (!panel) continue;
    figures.repeatedPictures += previous && *previous == panel->image;
    previous = &panel->image;
  }
}

}  // namespace

BeatCoverage measureBeats(const std::vector<KeyBeat>& beats, const Book& book,
                          const PanelSet& panels, int tickrate) {
  const auto placed = placedPanels(book, panels);
  BeatCoverage coverage;
  for (const std::string& kind : keyBeatKinds()) coverage.byKind[kind];
  int killPanels = 0, killsShown = 0, killsTold = 0, killsWithShot = 0;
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
    bool withShot = false, falls = false;
    for (const auto& [place, panel] : placed) {
      killPanels += panel && std::abs(panel->tick - beat.tick) < tickrate;
      withShot = withShot || (panel && showsShotOf(*panel, beat, tickrate));
      // Its fall: a panel in the second after it about the victim.
      falls = falls || (panel && panel->tick >= beat.tick && panel->tick <= beat.tick + tickrate &&
                        panel->mainEntity == beat.with);
    }
    // A kill told, by its shot or its fall (not a body seen in another kill's panel).
    if (!withShot && !falls) continue;
    ++killsTold;
    killsWithShot += withShot;
  }
  coverage.framesPerShownKill = killsShown ? static_cast<double>(killPanels) / killsShown : 0;
  coverage.killsWithShot = killsTold ? static_cast<double>(killsWithShot) / killsTold : 1;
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
                        const std::filesystem::path& panelsDir, int frames,
                        const std::vector<ReportPlayer>& players) {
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
  }
  // The words as the page places them (the layout may move a caption inside its window), in
  // the picture's pixels.
  for (const auto& [placed, panel] : placedPanels(book, panels)) {
    if (!panel || placed->balloons.empty() || panel->mask.empty() || placed->crop.empty()) continue;
    const cv::Mat mask = cv::imread((panelsDir / panel->mask).string(), cv::IMREAD_UNCHANGED);
    if (mask.empty()) continue;
    const double scale = placed->crop.width / placed->rect.width;  // picture pixels a point
    for (const Balloon& balloon : placed->balloons) {
      if (balloon.kind == BalloonKind::kSound) continue;  // sound effects belong over the action
      const Rect box{placed->crop.x + (balloon.box.x - placed->rect.x) * scale,
                     placed->crop.y + (balloon.box.y - placed->rect.y) * scale,
                     balloon.box.width * scale, balloon.box.height * scale};
      balloonArea += box.width * box.height;
      balloonCovered += coveredPixels(mask, box);
    }
  }
  int spoken = 0, speakerSeen = 0;
  double foreground = 0, kept = 0;
  std::vector<double> mainShares;
  PictureMeasures pictures(players);
  int shots = 0, shotsWithSound = 0;
  for (const auto& [placed, panel] : placedPanels(book, panels)) {
    ++figures.panels;
    if (showsShot(*placed)) {
      ++shots;
      shotsWithSound += std::any_of(placed->balloons.begin(), placed->balloons.end(),
                                    [](const Balloon& b) { return b.kind == BalloonKind::kSound; });
    }
    if (!panel) continue;
    const Rect& crop = placed->crop;
    if (!panel->mainEntity.empty() && panel->mainEntity == book.pov && !crop.empty()) {
      double share = 0;
      for (const PanelEntity& entity : panel->entities)
        if (entity.id == panel->mainEntity)
          share = overlapArea(entity.box, crop) / (crop.width * crop.height);
      mainShares.push_back(share);
    }
    pictures.add(*panel, crop, panelsDir);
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
  figures.mainShareMedian = median(mainShares);
  figures.mainUnder4Share =
      mainShares.empty()
          ? 0
          : static_cast<double>(std::count_if(mainShares.begin(), mainShares.end(),
                                              [](double share) { return share < 0.04; })) /
                mainShares.size();
  figures.darkPanelShare = pictures.darkShare();
  figures.soundOnShotShare = shots ? static_cast<double>(shotsWithSound) / shots : 1;
  figures.playerHueShare = pictures.hueShares();
  measurePages(book, panels, figures);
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
      "  \"speaker_in_picture_share\": {:.4f},\n  \"main_share_median\": {:.4f},\n"
      "  \"main_under_4_share\": {:.4f},\n  \"dark_panel_share\": {:.4f},\n"
      "  \"sound_on_shot_share\": {:.4f},\n  \"story_page_fill_least\": {:.4f},\n"
      "  \"last_page_fill\": {:.4f},\n  \"pages_with_two_sizes_share\": {:.4f},\n"
      "  \"repeated_pictures\": {},\n  \"player_hue_share\": {{",
      jsonQuoted(bookId), jsonQuoted(book.pov), book.levelOfDetail, figures.frames, figures.panels,
      figures.pages, figures.mainVisibleShare, figures.balloonOverForeground,
      figures.foregroundLostToPruning, figures.panelsWithNoEntity, figures.speakerInPictureShare,
      figures.mainShareMedian, figures.mainUnder4Share, figures.darkPanelShare,
      figures.soundOnShotShare, figures.storyPageFillLeast, figures.lastPageFill,
      figures.pagesWithTwoSizesShare, figures.repeatedPictures);
  const char* separator = "";
  for (const auto& [player, share] : figures.playerHueShare) {
    out += fmt::format("{}{}: {:.4f}", separator, jsonQuoted(player), share);
    separator = ", ";
  }
  out += "}";
  if (coverage) {
    out += fmt::format(
        ",\n  \"truth\": {{\n    \"beats\": {},\n    \"shown\": {},\n    \"share\": {:.4f}",
        coverage->all.beats, coverage->all.shown, coverage->share());
    for (const auto& [kind, count] : coverage->byKind) {
      out += fmt::format(",\n    {}: {{\"beats\": {}, \"shown\": {}}}", jsonQuoted(kind),
                         count.beats, count.shown);
    }
    out += fmt::format(
        ",\n    \"frames_per_shown_kill\": {:.2f},\n    \"span_covered_share\": {:.4f},\n"
        "    \"kills_with_shot_share\": {:.4f}",
        coverage->framesPerShownKill, coverage->spanCovered, coverage->killsWithShot);
    if (coverage->shownAtNextLevel)
      out +=
          fmt::format(",\n    \"shown_at_next_level_share\": {:.4f}", *coverage->shownAtNextLevel);
    out += "\n  }";
  }
  return out + "\n}\n";
}

}  // namespace gamecomic::pipeline
