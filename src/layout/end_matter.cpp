// The cast page of a printed book's end matter (see end_matter.h).
#include "layout/end_matter.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "core/text.h"

namespace gamecomic::layout {
namespace {

constexpr int kMostPortraits = 12;
constexpr double kLeastFigure = 40;       // image pixels tall: smaller is blocks, not a portrait
constexpr double kHeading = 54;           // points above the portraits for the page's heading
constexpr double kNameBand = 22;          // points under a portrait for its name
constexpr double kPortraitAspect = 0.75;  // width / height
constexpr int kDyingTicks = 12;           // before its death a monster is being shot
constexpr int kShotTicks = 53;  // a second and a half: a shot's frames, its line of fire drawn

struct Sitter {
  std::string name;  // as printed: "Green", "Imp"
  bool player = false;
  bool pov = false;
  int seen = 0;   // entities of its kind in the panels
  int first = 0;  // where it was first seen, in cast order
  struct Look {
    const Panel* panel = nullptr;
    Rect box;
    double score = 0;
    bool calm = true;   // not in the shots that kill it, their lines and bursts drawn over it
    bool whole = true;  // no edge of the picture cuts it
  };
  std::vector<Look> looks;  // in reading order
};

// How well a box shows its figure: its size, less where another figure stands over it (none
// where it hides half).
double portraitScore(const PanelEntity& sitter, const Panel& panel) {
  const Rect& box = sitter.box;
  double covered = 0;  // the largest share of the box another figure's box covers
  for (const PanelEntity& other : panel.entities) {
    if (other.id == sitter.id) continue;
    const double w = std::min(box.right(), other.box.right()) - std::max(box.x, other.box.x);
    const double h = std::min(box.bottom(), other.box.bottom()) - std::max(box.y, other.box.y);
    if (w > 0 && h > 0) covered = std::max(covered, w * h / (box.width * box.height));
  }
  // Half hidden, it is somebody else's portrait.
  if (covered > 0.5) return 0;
  return box.width * box.height * (1 - covered);
}

// The part of the panel's picture a portrait of the box shows: the figure with room around
// it, at the portrait's aspect, kept inside the picture where it fits.
Rect portraitCrop(const Rect& box, const Panel& panel, double aspect) {
  double height = std::max(box.height * 1.3, box.width * 1.2 / aspect);
  double width = height * aspect;
  const double scale = std::min({1.0, panel.width / width, panel.height / height});
  width *= scale;
  height *= scale;
  const double cx = box.x + box.width / 2;
  const double cy = box.y + box.height * 0.45;  // a little more room under the feet than above
  const double x = std::clamp(cx - width / 2, 0.0, std::max(0.0, panel.width - width));
  const double y = std::clamp(cy - height / 2, 0.0, std::max(0.0, panel.height - height));
  return Rect{x, y, width, height};
}

}  // namespace

std::optional<BookPage> castPage(const PanelSet& panels, const LayoutStyle& style) {
  // Who sits for a portrait: a player by its id, a monster by its kind.
  std::map<std::string, std::string> sitterOf;  // entity id to sitter key
  std::map<std::string, int> aliveUntil;        // entity id to the tick it is killed
  std::map<std::string, Sitter> sitters;
  for (const CastMember& member : panels.cast) {
    const bool player = member.role == "player";
    const std::string key = (player ? "p:" : "m:") + (player ? member.id : member.name);
    sitterOf[member.id] = key;
    if (member.until >= 0) aliveUntil[member.id] = member.until;
    auto [entry, fresh] = sitters.try_emplace(key);
    Sitter& sitter = entry->second;
    if (fresh) {
      sitter.name = capitalized(member.name);
      sitter.player = player;
      sitter.pov = member.id == panels.pov;
      sitter.first = static_cast<int>(sitters.size());
    }
    ++sitter.seen;
  }
  for (const Panel& panel : panels.panels) {
    for (const PanelEntity& shown : panel.entities) {
      const auto key = sitterOf.find(shown.id);
      if (key == sitterOf.end() || shown.box.height < kLeastFigure) continue;
      // Shot, falling or dead, it is no portrait: only a look from before its last second.
      const auto until = aliveUntil.find(shown.id);
      if (until != aliveUntil.end() && panel.tick > until->second - kDyingTicks) continue;
      const bool calm = until == aliveUntil.end() || panel.tick <= until->second - kShotTicks;
      const double score = portraitScore(shown, panel);
      const Rect& box = shown.box;
      const bool whole = box.x > 1 && box.y > 1 && box.right() < panel.width - 1 &&
                         box.bottom() < panel.height - 1;
      if (score > 0)
        sitters.at(key->second).looks.push_back({&panel, shown.box, score, calm, whole});
    }
  }
  // Each sitter's first good look (half as good as its best at least), a calm one where there
  // is one: a monster is seen largest where it is shot and falls, and a portrait shows it before.
  std::vector<Sitter> cast;
  for (auto& [key, sitter] : sitters) {
    // The looks that show it whole, then those of them that are calm, where there are any.
    for (const auto wanted : {&Sitter::Look::whole, &Sitter::Look::calm}) {
      if (std::any_of(sitter.looks.begin(), sitter.looks.end(),
                      [&](const Sitter::Look& look) { return look.*wanted; })) {
        std::erase_if(sitter.looks, [&](const Sitter::Look& look) { return !(look.*wanted); });
      }
    }
    if (sitter.looks.empty()) continue;
    double best = 0;
    for (const Sitter::Look& look : sitter.looks) best = std::max(best, look.score);
    const auto first =
        std::find_if(sitter.looks.begin(), sitter.looks.end(),
                     [&](const Sitter::Look& look) { return look.score >= best / 2; });
    sitter.looks = {*first};
    cast.push_back(sitter);
  }
  if (cast.empty()) return std::nullopt;
  std::sort(cast.begin(), cast.end(), [](const Sitter& a, const Sitter& b) {
    if (a.pov != b.pov) return a.pov;
    if (a.player != b.player) return a.player;
    if (!a.player && a.seen != b.seen) return a.seen > b.seen;
    return a.first < b.first;
  });
  if (cast.size() > kMostPortraits) cast.resize(kMostPortraits);

  // A grid under the heading: two columns for up to four, three for more.
  const Rect& live = style.geometry.live;
  const int count = static_cast<int>(cast.size());
  const int columns = count == 1 ? 1 : count <= 4 ? 2 : 3;
  const int rows = (count + columns - 1) / columns;
  const double cellWidth = (live.width - (columns - 1) * style.gutter) / columns;
  const double room = live.height - kHeading;
  double portraitHeight =
      std::min(cellWidth / kPortraitAspect, (room - (rows - 1) * style.gutter) / rows - kNameBand);
  const double portraitWidth = std::min(cellWidth, portraitHeight * kPortraitAspect);
  portraitHeight = portraitWidth / kPortraitAspect;
  const double cellHeight = portraitHeight + kNameBand;
  const double top =
      live.y + kHeading + std::max(0.0, (room - rows * cellHeight - (rows - 1) * style.gutter) / 2);

  BookPage page;
  page.kind = PageKind::kCast;
  page.label = "Cast";
  for (int i = 0; i < count; ++i) {
    const Sitter& sitter = cast[static_cast<size_t>(i)];
    const Sitter::Look& look = sitter.looks.front();
    const int row = i / columns;
    const int inRow = std::min(columns, count - row * columns);  // a short last row is centred
    const double rowLeft =
        live.x + (live.width - inRow * cellWidth - (inRow - 1) * style.gutter) / 2;
    int column = i % columns;
    if (style.geometry.rightToLeft) column = inRow - 1 - column;
    BookPanel portrait;
    portrait.panel = look.panel->id;
    portrait.type = PanelType::kNeutral;
    portrait.scene = look.panel->scene;
    portrait.rect =
        Rect{rowLeft + column * (cellWidth + style.gutter) + (cellWidth - portraitWidth) / 2,
             top + row * (cellHeight + style.gutter), portraitWidth, portraitHeight};
    portrait.crop = portraitCrop(look.box, *look.panel, kPortraitAspect);
    portrait.description = sitter.name;
    page.art.push_back(std::move(portrait));
  }
  return page;
}

}  // namespace gamecomic::layout
