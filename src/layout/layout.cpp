// §8: the greedy row fitting with B/S/F/N panels, pruning to aspect, and pages.
#include "layout/layout.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <map>
#include <optional>

#include "layout/end_matter.h"

namespace gamecomic::layout {
namespace {

// Moves the values toward their bounds by up to `excess` in total (positive: grow), in equal
// shares; returns what could not be placed.
double spread(std::vector<double*>& values, double excess, double low, double high) {
  for (int round = 0; round < 8 && std::abs(excess) > 1e-12; ++round) {
    std::vector<double*> movable;
    for (double* value : values) {
      if ((excess > 0 && *value < high - 1e-12) || (excess < 0 && *value > low + 1e-12))
        movable.push_back(value);
    }
    if (movable.empty()) break;
    const double share = excess / static_cast<double>(movable.size());
    for (double* value : movable) {
      const double moved = std::clamp(*value + share, low, high);
      excess -= moved - *value;
      *value = moved;
    }
  }
  return excess;
}

// The filler's ratio for the first `count` panels of a window whose other ratios are drawn;
// with `adjust`, the other B panels and then the N panels give or take, within their ranges,
// what the filler cannot, and last the S panels. False when the panels cannot make a row of k.
bool fitPrefix(const std::vector<PanelType>& window, size_t count, size_t filler,
               std::vector<double>& ratios, const LayoutStyle& style, bool adjust) {
  double fixed = 0;
  std::vector<double*> bigs;
  std::vector<double*> neutrals;
  std::vector<double*> smalls;
  for (size_t i = 0; i < count; ++i) {
    if (i == filler) continue;
    if (window[i] == PanelType::kNeutral) {
      ratios[i] = 1.0;
      neutrals.push_back(&ratios[i]);
    } else if (window[i] == PanelType::kBig) {
      bigs.push_back(&ratios[i]);
    } else if (window[i] == PanelType::kSmall) {
      smalls.push_back(&ratios[i]);
    } else {
      fixed += ratios[i];
    }
  }
  auto sum = [](const std::vector<double*>& values) {
    double total = 0;
    for (const double* value : values) total += *value;
    return total;
  };
  const double k = style.panelsPerRow;
  const double rest = k - fixed - sum(bigs) - sum(neutrals) - sum(smalls);  // the filler's share
  if (rest >= style.bigMin && rest <= style.bigMax) {
    ratios[filler] = rest;
    return true;
  }
  if (!adjust) return false;
  ratios[filler] = std::clamp(rest, style.bigMin, style.bigMax);
  double excess = rest - ratios[filler];
  excess = spread(bigs, excess, style.bigMin, style.bigMax);
  excess = spread(neutrals, excess, style.neutralMin, style.neutralMax);
  // Last, the S panels within their range (a B, an S and a B cannot all be kept otherwise).
  excess = spread(smalls, excess, style.smallMin, style.smallMax);
  return std::abs(excess) < 1e-9;
}

RowPlan regularRow(size_t count, RowFit fit) {
  RowPlan plan;
  plan.count = static_cast<int>(count);
  plan.ratios.assign(count, 1.0);
  plan.fit = fit;
  return plan;
}

}  // namespace

RowPlan planRow(const std::vector<PanelType>& window, const LayoutStyle& style, Rng& rng,
                bool everyPanel) {
  assert(!window.empty());
  const size_t k = static_cast<size_t>(style.panelsPerRow);
  const size_t n = std::min(window.size(), k);
  const auto firstBig =
      std::find(window.begin(), window.begin() + static_cast<long>(n), PanelType::kBig);

  // A short window (a scene or the book ends before k panels): the B and N panels stretch to
  // fill the row, as an artist widens the last panel of a sequence; S panels only when there
  // is no B or N, F panels (their balloons kept whole by the pruning) only when all are F.
  auto shortRow = [&] {
    RowPlan plan = regularRow(n, RowFit::kShort);
    for (const int tier : {0, 1, 2}) {
      auto stretches = [&](PanelType type) {
        return type == PanelType::kNeutral || type == PanelType::kBig ||
               (tier >= 1 && type == PanelType::kSmall) || tier == 2;
      };
      const auto stretchable =
          std::count_if(window.begin(), window.begin() + static_cast<long>(n), stretches);
      if (stretchable == 0) continue;
      const double share = 1 + double(k - n) / static_cast<double>(stretchable);
      for (size_t i = 0; i < n; ++i) {
        if (stretches(window[i])) plan.ratios[i] = share;
      }
      break;
    }
    return plan;
  };

  if (firstBig == window.begin() + static_cast<long>(n)) {
    return n == k ? regularRow(k, RowFit::kRegular) : shortRow();
  }

  const size_t filler = static_cast<size_t>(firstBig - window.begin());
  // Two B panels side by side open the row: they share it evenly, a double spread of action.
  const double half = style.panelsPerRow / 2.0;
  if (filler == 0 && n >= 2 && (n == 2 || !everyPanel) && window[1] == PanelType::kBig &&
      half >= style.bigMin && half <= style.bigMax) {
    RowPlan plan;
    plan.count = 2;
    plan.ratios = {half, half};
    plan.fit = RowFit::kExpanded;
    return plan;
  }

  std::vector<double> ratios(n, 1.0);
  for (int attempt = 0; attempt < style.tries; ++attempt) {
    for (size_t i = 0; i < n; ++i) {
      ratios[i] = 1.0;
      if (i == filler) continue;
      if (window[i] == PanelType::kBig) ratios[i] = rng.uniform(style.bigMin, style.bigMax);
      if (window[i] == PanelType::kSmall) ratios[i] = rng.uniform(style.smallMin, style.smallMax);
    }
    // The filler alone first, then with the other B and the N panels giving or taking; the
    // most panels first.
    for (const bool adjust : {false, true}) {
      for (size_t count = n; count > (everyPanel ? n - 1 : filler); --count) {
        std::vector<double> trial = ratios;
        if (fitPrefix(window, count, filler, trial, style, adjust)) {
          RowPlan plan;
          plan.count = static_cast<int>(count);
          plan.ratios.assign(trial.begin(), trial.begin() + static_cast<long>(count));
          plan.fit = RowFit::kExpanded;
          return plan;
        }
      }
    }
  }
  return n == k ? regularRow(n, RowFit::kFallback) : shortRow();
}

Rect pruneToAspect(const Panel& panel, double aspect, double keep) {
  assert(aspect > 0);
  assert(keep >= 0 && keep <= 1);
  const double width = panel.width;
  const double height = panel.height;
  Rect crop;
  if (width / height > aspect) {
    crop.width = std::max(height * aspect, width * keep);
    crop.height = crop.width / aspect;
  } else {
    crop.height = std::max(width / aspect, height * keep);
    crop.width = crop.height * aspect;
  }

  // What must stay whole: the balloons and the subject.
  bool hasKept = false;
  double bx0 = 0, by0 = 0, bx1 = 0, by1 = 0;
  auto keepWhole = [&](const Rect& box) {
    if (!hasKept) {
      bx0 = box.x, by0 = box.y, bx1 = box.right(), by1 = box.bottom();
      hasKept = true;
    } else {
      bx0 = std::min(bx0, box.x), by0 = std::min(by0, box.y);
      bx1 = std::max(bx1, box.right()), by1 = std::max(by1, box.bottom());
    }
  };
  for (const auto& balloon : panel.balloons) {
    Rect box = balloon.box;
    if (balloon.tail) {  // the tail's tip is part of the balloon
      const double x0 = std::min(box.x, balloon.tail->x), y0 = std::min(box.y, balloon.tail->y);
      const double x1 = std::max(box.right(), balloon.tail->x);
      const double y1 = std::max(box.bottom(), balloon.tail->y);
      box = Rect{x0, y0, x1 - x0, y1 - y0};
    }
    keepWhole(box);
  }
  // A panel that cut off the one who acts would lose its action.
  const auto main = std::find_if(panel.entities.begin(), panel.entities.end(),
                                 [&](const PanelEntity& e) { return e.id == panel.mainEntity; });
  if (!panel.mainEntity.empty() && main != panel.entities.end()) keepWhole(main->box);
  if (hasKept) {
    // Balloons and the subject are never cut: widen the window (past the image if need be) to
    // hold them.
    const double grow = std::max({1.0, (bx1 - bx0) / crop.width, (by1 - by0) / crop.height});
    crop.width *= grow;
    crop.height *= grow;
  }

  auto place = [](double size, double window, double fg0, double fg1, bool hasFg, bool hasB,
                  double b0, double b1) {
    double start = (size - window) / 2;  // symmetric
    if (hasFg && fg1 - fg0 <= window) start = std::clamp(start, fg1 - window, fg0);
    if (window <= size) start = std::clamp(start, 0.0, size - window);
    if (hasB) start = std::clamp(start, b1 - window, b0);
    return start;
  };
  const Rect& fg = panel.foreground;
  const bool hasFg = !fg.empty();
  crop.x = place(width, crop.width, fg.x, fg.right(), hasFg, hasKept, bx0, bx1);
  crop.y = place(height, crop.height, fg.y, fg.bottom(), hasFg, hasKept, by0, by1);
  return crop;
}

namespace {

bool overlaps(const Rect& a, const Rect& b) {
  return a.x < b.right() && b.x < a.right() && a.y < b.bottom() && b.y < a.bottom();
}

bool holds(const Rect& window, const Rect& box) {
  return box.x >= window.x - 1e-6 && box.right() <= window.right() + 1e-6 &&
         box.y >= window.y - 1e-6 && box.bottom() <= window.bottom() + 1e-6;
}

// A caption belongs to the panel's corner, not to a place in the picture: where the window that
// keeps the rest would cut one, it moves inside the window instead of widening it, as long as it
// then covers no one and no other words, and the window loses no one it showed whole. The panel
// with its captions moved, or nothing when one cannot move.
std::optional<Panel> captionsMovedInside(const Panel& panel, double aspect, double keep,
                                         Rect& crop) {
  Panel rest = panel;
  std::erase_if(rest.balloons, [](const Balloon& b) { return b.kind == BalloonKind::kCaption; });
  if (rest.balloons.size() == panel.balloons.size()) return std::nullopt;
  crop = pruneToAspect(rest, aspect, keep);
  // Nobody the window with the captions showed whole is lost (the target of a shot, the one
  // spoken to).
  const Rect wide = pruneToAspect(panel, aspect, keep);
  for (const PanelEntity& entity : panel.entities)
    if (holds(wide, entity.box) && !holds(crop, entity.box)) return std::nullopt;
  std::vector<Rect> taken;
  for (const Balloon& balloon : rest.balloons) taken.push_back(balloon.box);
  for (const PanelEntity& entity : panel.entities) taken.push_back(entity.box);
  const double inset = 0.02 * std::min(crop.width, crop.height);
  Panel moved = panel;
  for (Balloon& balloon : moved.balloons) {
    if (balloon.kind != BalloonKind::kCaption) continue;
    Rect& box = balloon.box;
    if (box.width > crop.width - 2 * inset || box.height > crop.height - 2 * inset)
      return std::nullopt;
    if (holds(crop, box)) continue;
    box.x = std::clamp(box.x, crop.x + inset, crop.right() - inset - box.width);
    box.y = std::clamp(box.y, crop.y + inset, crop.bottom() - inset - box.height);
    if (std::any_of(taken.begin(), taken.end(), [&](const Rect& r) { return overlaps(r, box); }))
      return std::nullopt;
    taken.push_back(box);
  }
  return moved;
}

BookPanel placePanel(const Panel& original, Rect rect, double ratio, double keep) {
  Rect moveCrop;
  const std::optional<Panel> moved =
      captionsMovedInside(original, rect.width / rect.height, keep, moveCrop);
  const Panel& panel = moved ? *moved : original;
  BookPanel placed;
  placed.panel = panel.id;
  placed.type = panel.type;
  placed.ratio = ratio;
  placed.rect = rect;
  placed.crop = moved ? moveCrop : pruneToAspect(panel, rect.width / rect.height, keep);
  placed.scene = panel.scene;
  placed.description = panel.description;
  const double scale = rect.width / placed.crop.width;
  auto toPage = [&](Point p) {
    return Point{rect.x + (p.x - placed.crop.x) * scale, rect.y + (p.y - placed.crop.y) * scale};
  };
  for (const auto& balloon : panel.balloons) {
    Balloon onPage = balloon;
    const Point corner = toPage({balloon.box.x, balloon.box.y});
    onPage.box = Rect{corner.x, corner.y, balloon.box.width * scale, balloon.box.height * scale};
    if (balloon.tail) onPage.tail = toPage(*balloon.tail);
    onPage.fontSize = balloon.fontSize * scale;
    placed.balloons.push_back(std::move(onPage));
  }
  return placed;
}

// The rows of the page's grid a row takes: a peak's row two.
size_t slotsOf(const BookRow& row) { return row.fit == RowFit::kPeak ? 2 : 1; }
size_t slotsOf(const std::vector<BookRow>& rows) {
  size_t slots = 0;
  for (const BookRow& row : rows) slots += slotsOf(row);
  return slots;
}

// Rows grow to fill a page's live area: a row with a big panel twice as fast as the others (the
// story's peak takes the room), none past twice its height.
void fillPage(std::vector<BookRow>& rows, const LayoutStyle& style) {
  if (rows.empty()) return;
  const double room = style.geometry.live.height + style.gutter;
  std::vector<double*> heights;
  std::vector<double> base, weight;
  double used = 0;
  for (BookRow& row : rows) {
    used += row.height + style.gutter;
    heights.push_back(&row.height);
    base.push_back(row.height);
    const bool big = std::any_of(row.panels.begin(), row.panels.end(),
                                 [](const BookPanel& p) { return p.type == PanelType::kBig; });
    weight.push_back(big ? 2.0 : 1.0);
  }
  double excess = room - used;
  for (int round = 0; round < 4 && excess > 1e-9; ++round) {
    double weights = 0;
    for (size_t i = 0; i < rows.size(); ++i)
      if (*heights[i] < 2 * base[i] - 1e-9) weights += weight[i];
    if (weights <= 0) break;
    const double share = excess / weights;
    for (size_t i = 0; i < rows.size(); ++i) {
      if (*heights[i] >= 2 * base[i] - 1e-9) continue;
      const double grown = std::min(2 * base[i], *heights[i] + share * weight[i]);
      excess -= grown - *heights[i];
      *heights[i] = grown;
    }
  }
}

// The last story page at least half full: rows from the page before it move over until both
// are, and the page before grows its rows to stay full; a book of one page that is not gets
// taller rows.
void balanceLastPage(Book& book, const LayoutStyle& style) {
  if (book.pages.empty() || book.pages.back().kind != PageKind::kStory) return;
  std::vector<BookRow>& last = book.pages.back().rows;
  if (last.empty()) return;
  const size_t half = (static_cast<size_t>(style.rowsPerPage) + 1) / 2;
  if (book.pages.size() >= 2 && book.pages[book.pages.size() - 2].kind == PageKind::kStory) {
    std::vector<BookRow>& before = book.pages[book.pages.size() - 2].rows;
    while (slotsOf(last) < half && slotsOf(before) - slotsOf(before.back()) >= half &&
           (before.back().fit != RowFit::kPeak ||
            std::none_of(last.begin(), last.end(),
                         [](const BookRow& row) { return row.fit == RowFit::kPeak; }))) {
      last.insert(last.begin(), std::move(before.back()));
      before.pop_back();
    }
    fillPage(before, style);
    if (slotsOf(last) >= half) return;
  }
  // Rows with their gutters filling half the live area at least.
  const double room = (style.geometry.live.height + style.gutter) / 2;
  const double unit = room / static_cast<double>(slotsOf(last)) - style.gutter;
  for (BookRow& row : last)
    row.height = std::max(row.height, unit * static_cast<double>(slotsOf(row)) +
                                          style.gutter * static_cast<double>(slotsOf(row) - 1));
}

}  // namespace

Book layoutBook(const PanelSet& panels, const LayoutStyle& style, uint64_t seed) {
  Book book;
  book.seed = seed;
  book.title = panels.title;
  book.session = panels.session;
  book.map = panels.map;
  book.levelName = panels.levelName;
  book.pov = panels.pov;
  book.povName = panels.povName;
  book.levelOfDetail = panels.levelOfDetail;
  book.date = panels.date;
  book.geometry = style.geometry;
  book.panelsPerRow = style.panelsPerRow;
  book.gutter = style.gutter;
  book.scenes = panels.scenes;
  const Rect& live = style.geometry.live;
  book.regularWidth = (live.width + style.gutter) / style.panelsPerRow;
  book.rowHeight = (live.height + style.gutter) / style.rowsPerPage - style.gutter;

  if (style.titlePage) {
    BookPage title;
    title.kind = PageKind::kTitle;
    title.label = "Cover";
    if (panels.cover || !panels.panels.empty()) {
      // The cover art: the set's picture for it (the story's strongest moment, framed for the
      // cover), or else the panel that shows the most of its characters, a big one (an
      // exposition or a crowded moment) first, without its balloons, in the middle of the page.
      const Panel* art = panels.cover ? &*panels.cover : &panels.panels.front();
      auto shown = [](const Panel& panel) {
        const double area =
            panel.foreground.empty() ? 0 : panel.foreground.width * panel.foreground.height;
        const double share = area / std::max(1.0, static_cast<double>(panel.width) * panel.height);
        // A figure that fills the frame is a close-up, not a cover: the share counts up to a third.
        return std::min(share, 0.33) - std::max(0.0, share - 0.5) +
               (panel.type == PanelType::kBig ? 0.05 : 0.0);
      };
      for (const auto& panel : panels.panels) {
        if (!panels.cover && shown(panel) > shown(*art)) art = &panel;
      }
      Panel clean = *art;
      clean.balloons.clear();
      const Rect rect{live.x, live.y + live.height * 0.24, live.width, live.height * 0.54};
      title.art.push_back(placePanel(clean, rect, style.panelsPerRow, style.keepPicture));
      // A cover printed apart has a back: a picture of the story's first two thirds (the end
      // is the book's to tell), another moment than the front's (ten seconds away, in another
      // scene where one can), the one that shows most of its characters.
      const Panel* back = nullptr;
      const size_t before = std::max<size_t>(1, panels.panels.size() * 2 / 3);
      auto apart = [&](const Panel& panel) {
        return (panel.scene != art->scene ? 2 : 0) + (std::abs(panel.tick - art->tick) > 350);
      };
      for (size_t i = 0; style.geometry.separateCover && i < before; ++i) {
        const Panel& panel = panels.panels[i];
        if (&panel == art) continue;
        if (!back || apart(panel) > apart(*back) ||
            (apart(panel) == apart(*back) && shown(panel) > shown(*back)))
          back = &panel;
      }
      if (back) {
        Panel picture = *back;
        picture.balloons.clear();
        title.art.push_back(placePanel(
            picture, Rect{live.x, live.y + live.height * 0.16, live.width, live.height * 0.42},
            style.panelsPerRow, style.keepPicture));
      }
    }
    book.pages.push_back(std::move(title));
  }

  Rng rng(seed, 0x6c61796f7574ULL);  // a stream of its own for layout
  std::map<std::string, const Panel*> panelOf;
  for (const Panel& panel : panels.panels) panelOf[panel.id] = &panel;
  // The panels of the scene from i on (all of them when scenes do not start rows).
  auto leftInScene = [&](size_t i) {
    size_t end = i;
    while (end < panels.panels.size() &&
           (!style.sceneStartsRow || panels.panels[end].scene == panels.panels[i].scene))
      ++end;
    return end - i;
  };
  const size_t k = static_cast<size_t>(style.panelsPerRow);
  size_t next = 0;
  size_t partnerLeft = panels.panels.size();  // a peak whose partner's tall row is full
  int storyPage = 0;
  BookPage* page = nullptr;
  while (next < panels.panels.size()) {
    // The window: the next k panels, cut at a scene break when scenes start rows. A scene's
    // one panel does not make a row alone, stretched past its type: the next scene's panels
    // complete the row.
    const size_t left = leftInScene(next);
    const bool lone = left == 1 && next + 1 < panels.panels.size();
    std::vector<PanelType> window;
    for (size_t i = next; i < panels.panels.size() && window.size() < k; ++i) {
      if (i >= next + left && !lone) break;
      // A peak opens a row of its own (a tall one).
      if (i > next + 1 && panels.panels[i].peak && !panels.panels[i - 1].peak) break;
      window.push_back(panels.panels[i].type);
    }
    // A peak takes a row of two rows' height: alone, with the peak beside it in its scene, or
    // with the one panel before it (a row of one would be stretched thin); on a page with the
    // room, else on the next, the rows before growing to fill theirs.
    const size_t grid = static_cast<size_t>(style.rowsPerPage);
    size_t peaks = 0;
    auto peak = [&](size_t i) { return panels.panels[i].peak && i != partnerLeft; };
    if (grid >= 3 && peak(next)) {
      peaks = 1;
      if (left >= 2 && peak(next + 1)) peaks = 2;
    } else if (grid >= 3 && left >= 2 && peak(next + 1)) {
      peaks = 2;
    }
    const size_t used = page ? slotsOf(page->rows) : grid;
    if (peaks > 0 && used + 2 > grid && used < grid) {
      fillPage(page->rows, style);
      page = nullptr;
    }
    RowPlan plan;
    if (peaks > 0) {
      plan.count = static_cast<int>(peaks);
      plan.ratios.assign(peaks, style.panelsPerRow / static_cast<double>(peaks));
      plan.fit = RowFit::kPeak;
    } else {
      plan = planRow(window, style, rng);
    }
    // The panel after the row, when it is the last of its scene and would be alone on its row.
    const size_t after = next + static_cast<size_t>(plan.count);
    const bool orphan = after < panels.panels.size() && leftInScene(after) == 1 &&
                        panels.panels[after].scene == panels.panels[after - 1].scene;
    // (A peak's row is as it is.)
    if (peaks == 0 && orphan && window.size() > static_cast<size_t>(plan.count)) {
      // The row takes it too.
      plan = planRow({window.begin(), window.begin() + plan.count + 1}, style, rng, true);
    } else if (peaks == 0 && orphan && plan.count >= 3) {
      // The row leaves it a partner.
      window.resize(static_cast<size_t>(plan.count) - 1);
      plan = planRow(window, style, rng);
    }

    if (!page || slotsOf(page->rows) + slotsOf(BookRow{.fit = plan.fit}) > grid) {
      BookPage fresh;
      fresh.kind = PageKind::kStory;
      fresh.number = ++storyPage;
      fresh.label = std::to_string(storyPage);
      book.pages.push_back(std::move(fresh));
      page = &book.pages.back();
    }
    BookRow row;
    row.fit = plan.fit;
    row.height = plan.fit == RowFit::kPeak ? 2 * book.rowHeight + style.gutter : book.rowHeight;
    double offset = 0;  // in units from the row's reading start
    for (int i = 0; i < plan.count; ++i) {
      const Panel& panel = panels.panels[next + static_cast<size_t>(i)];
      const double cell = plan.ratios[static_cast<size_t>(i)] * book.regularWidth;
      const double width = cell - style.gutter;
      const double x =
          style.geometry.rightToLeft ? live.x + live.width - offset - width : live.x + offset;
      // Where it goes across the row; it is placed (pruned, its balloons moved onto the page)
      // once the pages are balanced and the rows' heights known.
      BookPanel placed;
      placed.panel = panel.id;
      placed.type = panel.type;
      placed.ratio = plan.ratios[static_cast<size_t>(i)];
      placed.rect = Rect{x, 0, width, row.height};
      row.panels.push_back(std::move(placed));
      offset += cell;
    }
    page->rows.push_back(std::move(row));
    next += static_cast<size_t>(plan.count);
    // A tall row that took the panel before a pair of peaks leaves the pair's second to the
    // rows of the usual height.
    if (plan.fit == RowFit::kPeak && next < panels.panels.size() && panels.panels[next].peak &&
        panels.panels[next - 1].peak)
      partnerLeft = next;
  }
  balanceLastPage(book, style);
  // Rows top down from the live area's top, each panel placed again at its row's place.
  for (BookPage& story : book.pages) {
    double y = live.y;
    for (BookRow& row : story.rows) {
      row.y = y;
      for (BookPanel& placed : row.panels) {
        placed = placePanel(*panelOf.at(placed.panel),
                            Rect{placed.rect.x, row.y, placed.rect.width, row.height}, placed.ratio,
                            style.keepPicture);
      }
      y += row.height + style.gutter;
    }
  }
  // A printed book's pages at least minPages and a multiple of padPagesTo: the cast where two
  // pages or more are to fill, an end page, then blank pages.
  if (style.padPagesTo > 1 || style.minPages > 0) {
    auto printed = [&] {
      return static_cast<int>(
          std::count_if(book.pages.begin(), book.pages.end(), [&](const BookPage& p) {
            return !(style.geometry.separateCover && p.kind == PageKind::kTitle);
          }));
    };
    const int padTo = std::max(1, style.padPagesTo);
    const int wanted = (std::max(style.minPages, printed()) + padTo - 1) / padTo * padTo;
    if (wanted - printed() >= 2) {
      if (auto cast = castPage(panels, style)) book.pages.push_back(std::move(*cast));
    }
    if (printed() < wanted) {
      BookPage end;
      end.kind = PageKind::kEnd;
      end.label = "End";
      book.pages.push_back(std::move(end));
    }
    while (printed() < wanted) {
      BookPage blank;
      blank.kind = PageKind::kBlank;
      blank.label = "Blank";
      book.pages.push_back(std::move(blank));
    }
  }
  // Where each scene starts.
  int previousScene = -1;
  for (BookPage& story : book.pages) {
    for (const BookRow& row : story.rows) {
      for (const BookPanel& placed : row.panels) {
        if (placed.scene != previousScene) story.scenesStarting.push_back(placed.scene);
        previousScene = placed.scene;
      }
    }
  }
  return book;
}

}  // namespace gamecomic::layout
