// The layout stage (§8): rows of k regular widths, B/S ratios, pruning, pages, book.xml.
#include "layout/layout.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/atomic_file.h"
#include "core/style_sheet.h"
#include "core/text.h"
#include "layout/synthetic_panels.h"
#include "support/test_paths.h"

namespace gamecomic {
namespace {

using layout::LayoutStyle;
using testing::makePanel;

const std::filesystem::path kStyles = testing::sourceDir() / "styles";

LayoutStyle styleNamed(const std::string& name) {
  return layout::readLayoutStyle(StyleSheet::load(name, {kStyles}));
}

// A long run of panels of every type, in a mix that makes every case of the row fitting.
PanelSet mixedPanels(int count, int scenes = 4) {
  PanelSet set;
  Rng rng(99);
  for (int s = 0; s < scenes; ++s)
    set.scenes.push_back(PanelScene{"Scene", "z", s * 100, s * 100 + 99});
  const PanelType types[] = {PanelType::kBig, PanelType::kSmall, PanelType::kFixed,
                             PanelType::kNeutral};
  for (int i = 0; i < count; ++i) {
    Panel panel = makePanel("p" + std::to_string(i), types[rng.uniformInt(0, 3)]);
    panel.scene = i * scenes / count;
    panel.foreground = Rect{300, 200, 150, 300};
    if (panel.type == PanelType::kFixed) {
      panel.balloons.push_back(Balloon{BalloonKind::kSpeech, "green", "Cover me!",
                                       Rect{40, 20, 220, 110}, Point{330, 220}, 0});
    }
    set.panels.push_back(panel);
  }
  return set;
}

template <typename F>
void forEachRow(const Book& book, F f) {
  for (const auto& page : book.pages) {
    for (const auto& row : page.rows) f(row);
  }
}

}  // namespace

TEST_CASE("every row is k regular widths long within half a point") {
  for (const std::string name : {"classic", "a4", "web", "manga", "pod"}) {
    const LayoutStyle style = styleNamed(name);
    const Book book = layout::layoutBook(mixedPanels(200), style, 7);
    int checked = 0;
    forEachRow(book, [&](const BookRow& row) {
      if (row.fit == RowFit::kShort) return;
      if (row.fit == RowFit::kFallback && row.panels.size() < size_t(book.panelsPerRow)) return;
      double length = 0;
      for (const auto& panel : row.panels) length += panel.rect.width + book.gutter;
      INFO(name << " row at y=" << row.y << " fit " << rowFitName(row.fit));
      CHECK(std::abs(length - book.panelsPerRow * book.regularWidth) <= 0.5);
      ++checked;
    });
    CHECK(checked > 20);
  }
}

TEST_CASE("every B and S ratio lies in its range unless the row fell back") {
  const LayoutStyle style = styleNamed("a4");
  int big = 0, small = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const Book book = layout::layoutBook(mixedPanels(120), style, seed);
    forEachRow(book, [&](const BookRow& row) {
      if (row.fit != RowFit::kExpanded) return;
      for (const auto& panel : row.panels) {
        if (panel.type == PanelType::kBig) {
          CHECK(panel.ratio >= style.bigMin - 1e-9);
          CHECK(panel.ratio <= style.bigMax + 1e-9);
          ++big;
        }
        if (panel.type == PanelType::kSmall) {
          CHECK(panel.ratio >= style.smallMin - 1e-9);
          CHECK(panel.ratio <= style.smallMax + 1e-9);
          ++small;
        }
        if (panel.type == PanelType::kFixed) CHECK(panel.ratio == 1.0);
      }
    });
  }
  CHECK(big > 50);
  CHECK(small > 50);
}

TEST_CASE("a row with no B panel holds k panels at regular size") {
  LayoutStyle style = styleNamed("a4");
  Rng rng(1);
  const auto plan = layout::planRow(
      {PanelType::kSmall, PanelType::kNeutral, PanelType::kFixed, PanelType::kSmall}, style, rng);
  CHECK(plan.fit == RowFit::kRegular);
  CHECK(plan.count == 4);
  CHECK(plan.ratios == std::vector<double>{1, 1, 1, 1});
}

TEST_CASE("the first B panel fills the row after the others take their random sizes") {
  LayoutStyle style = styleNamed("a4");
  Rng rng(5);
  const auto plan = layout::planRow(
      {PanelType::kSmall, PanelType::kBig, PanelType::kSmall, PanelType::kFixed}, style, rng);
  REQUIRE(plan.fit == RowFit::kExpanded);
  double sum = 0;
  for (const double ratio : plan.ratios) sum += ratio;
  CHECK(sum == Approx(4.0));
  CHECK(plan.ratios[1] >= 1.2);
  CHECK(plan.ratios[1] <= 2.0);
}

TEST_CASE("two consecutive B panels share a row evenly") {
  LayoutStyle style = styleNamed("a4");
  Rng rng(3);
  const auto plan = layout::planRow(
      {PanelType::kBig, PanelType::kBig, PanelType::kNeutral, PanelType::kNeutral}, style, rng);
  CHECK(plan.fit == RowFit::kExpanded);
  CHECK(plan.count == 2);
  CHECK(plan.ratios == std::vector<double>{2.0, 2.0});
}

TEST_CASE("a row that cannot be fitted falls back to regular sizes after the tries") {
  LayoutStyle style = styleNamed("a4");
  style.bigMax = 1.3;  // with three F panels the filler would need 1.0 (four) or 2.0 (three)
  Rng rng(3);
  const auto plan = layout::planRow(
      {PanelType::kBig, PanelType::kFixed, PanelType::kFixed, PanelType::kFixed}, style, rng);
  CHECK(plan.fit == RowFit::kFallback);
  CHECK(plan.ratios == std::vector<double>{1, 1, 1, 1});
}

TEST_CASE("the last panels of a scene stretch to fill the row, F panels only when all are F") {
  LayoutStyle style = styleNamed("a4");
  Rng rng(3);
  const auto plan = layout::planRow({PanelType::kSmall, PanelType::kNeutral}, style, rng);
  CHECK(plan.fit == RowFit::kShort);
  CHECK(plan.ratios == std::vector<double>{1, 3});
  const auto smallOnly = layout::planRow({PanelType::kSmall, PanelType::kFixed}, style, rng);
  CHECK(smallOnly.ratios == std::vector<double>{3, 1});
  const auto fixedOnly = layout::planRow({PanelType::kFixed, PanelType::kFixed}, style, rng);
  CHECK(fixedOnly.ratios == std::vector<double>{2, 2});
}

TEST_CASE("the same seed gives the same book and another seed another") {
  const auto dir = testing::scratchDir("layout-seed");
  const LayoutStyle style = styleNamed("classic");
  const PanelSet panels = mixedPanels(80);
  writeBook(layout::layoutBook(panels, style, 42), dir / "a.xml");
  writeBook(layout::layoutBook(panels, style, 42), dir / "b.xml");
  writeBook(layout::layoutBook(panels, style, 43), dir / "c.xml");
  CHECK(readWholeFile(dir / "a.xml") == readWholeFile(dir / "b.xml"));
  CHECK(readWholeFile(dir / "a.xml") != readWholeFile(dir / "c.xml"));
}

TEST_CASE("pruning a wide image cuts left and right symmetrically") {
  Panel panel = makePanel("p", PanelType::kNeutral, 800, 600);
  const Rect crop = layout::pruneToAspect(panel, 1.0);
  CHECK(crop.width == Approx(600));
  CHECK(crop.height == Approx(600));
  CHECK(crop.x == Approx(100));
  CHECK(crop.y == Approx(0));
}

TEST_CASE("pruning for a widened panel cuts top and bottom symmetrically") {
  Panel panel = makePanel("p", PanelType::kBig, 800, 600);
  const Rect crop = layout::pruneToAspect(panel, 2.0);
  CHECK(crop.width == Approx(800));
  CHECK(crop.height == Approx(400));
  CHECK(crop.y == Approx(100));
}

TEST_CASE("pruning shifts only as far as needed to keep the foreground whole") {
  Panel panel = makePanel("p", PanelType::kSmall, 800, 600);
  panel.foreground = Rect{20, 100, 300, 400};            // at the left edge
  const Rect crop = layout::pruneToAspect(panel, 0.75);  // 450 wide
  CHECK(crop.width == Approx(450));
  CHECK(crop.x == Approx(20));  // from 175 (centred) to the foreground's left edge, no further
  CHECK(crop.x <= panel.foreground.x);
  CHECK(crop.right() >= panel.foreground.right());
}

TEST_CASE("pruning keeps the foreground box whenever the aspect allows") {
  Rng rng(11);
  int kept = 0;
  for (int i = 0; i < 500; ++i) {
    Panel panel = makePanel("p", PanelType::kNeutral, 800, 600);
    const double w = rng.uniform(20, 500), h = rng.uniform(20, 400);
    panel.foreground = Rect{rng.uniform(0, 800 - w), rng.uniform(0, 600 - h), w, h};
    const double aspect = rng.uniform(0.5, 3.0);
    const Rect crop = layout::pruneToAspect(panel, aspect);
    CHECK(crop.width / crop.height == Approx(aspect));
    CHECK(crop.x >= -1e-9);
    CHECK(crop.y >= -1e-9);
    CHECK(crop.right() <= 800 + 1e-9);
    CHECK(crop.bottom() <= 600 + 1e-9);
    if (w <= crop.width && h <= crop.height) {
      CHECK(crop.x <= panel.foreground.x + 1e-9);
      CHECK(crop.right() >= panel.foreground.right() - 1e-9);
      CHECK(crop.y <= panel.foreground.y + 1e-9);
      CHECK(crop.bottom() >= panel.foreground.bottom() - 1e-9);
      ++kept;
    }
  }
  CHECK(kept > 100);
}

TEST_CASE("pruning never cuts a balloon, even past the image") {
  Panel panel = makePanel("p", PanelType::kFixed, 800, 600);
  panel.balloons.push_back(
      Balloon{BalloonKind::kSpeech, "green", "Hi", Rect{20, 20, 300, 100}, Point{700, 300}, 0});
  const Rect crop = layout::pruneToAspect(panel, 0.5);  // a narrow panel: 300 wide from the image
  CHECK(crop.x <= 20);
  CHECK(crop.right() >= 700);
  CHECK(crop.width / crop.height == Approx(0.5));
}

TEST_CASE("a caption the window would cut moves into the window's corner instead of widening it") {
  const LayoutStyle style = styleNamed("classic");
  PanelSet set;
  set.scenes.push_back(PanelScene{"Scene", "z", 0, 99});
  for (int i = 0; i < 3; ++i) {
    Panel panel = makePanel("p" + std::to_string(i), PanelType::kNeutral, 800, 600);
    panel.mainEntity = "green";
    panel.entities.push_back(PanelEntity{"green", Point{675, 220}, Rect{600, 200, 150, 300}});
    panel.foreground = panel.entities.back().box;
    set.panels.push_back(panel);
  }
  // The first one's caption sits at the picture's far corner from its subject.
  set.panels[0].balloons.push_back(
      Balloon{BalloonKind::kCaption, "", "Later…", Rect{20, 20, 200, 80}, std::nullopt, 0});
  // The second's too, but as tall as the picture: it cannot move without covering the subject.
  set.panels[1].balloons.push_back(
      Balloon{BalloonKind::kCaption, "", "Later…", Rect{20, 20, 200, 560}, std::nullopt, 0});
  const Book book = layout::layoutBook(set, style, 1);
  const BookRow& row = book.pages.at(1).rows.at(0);
  REQUIRE(row.panels.size() == 3);
  const BookPanel& moved = row.panels[0];
  CHECK(moved.crop.width / moved.crop.height == Approx(moved.rect.width / moved.rect.height));
  CHECK(moved.crop.height == Approx(600));  // not widened past the picture to hold the caption
  CHECK(moved.crop.x > 20);
  REQUIRE(moved.balloons.size() == 1);
  const Rect& caption = moved.balloons[0].box;
  CHECK(caption.x >= moved.rect.x - 1e-6);
  CHECK(caption.right() <= moved.rect.right() + 1e-6);
  CHECK(caption.y >= moved.rect.y - 1e-6);
  // The subject, on the page, is not under it.
  const double scale = moved.rect.width / moved.crop.width;
  const double subjectLeft = moved.rect.x + (600 - moved.crop.x) * scale;
  const double subjectTop = moved.rect.y + (200 - moved.crop.y) * scale;
  CHECK((caption.right() <= subjectLeft + 1e-6 || caption.bottom() <= subjectTop + 1e-6));
  // The one that cannot move keeps its place, and the window reaches it.
  const BookPanel& kept = row.panels[1];
  CHECK(kept.crop.x <= 20 + 1e-6);
}

TEST_CASE("no balloon leaves its panel on the page") {
  for (const std::string name : {"classic", "manga"}) {
    const Book book = layout::layoutBook(mixedPanels(100), styleNamed(name), 3);
    int balloons = 0;
    forEachRow(book, [&](const BookRow& row) {
      for (const auto& panel : row.panels) {
        for (const auto& balloon : panel.balloons) {
          const Rect& r = panel.rect;
          CHECK(balloon.box.x >= r.x - 1e-6);
          CHECK(balloon.box.right() <= r.right() + 1e-6);
          CHECK(balloon.box.y >= r.y - 1e-6);
          CHECK(balloon.box.bottom() <= r.bottom() + 1e-6);
          REQUIRE(balloon.tail);
          CHECK(balloon.tail->x >= r.x - 1e-6);
          CHECK(balloon.tail->x <= r.right() + 1e-6);
          ++balloons;
        }
      }
    });
    CHECK(balloons > 10);
  }
}

TEST_CASE("rows fill the live area and a new scene starts a new row") {
  const LayoutStyle style = styleNamed("classic");
  const PanelSet panels = mixedPanels(90, 6);
  const Book book = layout::layoutBook(panels, style, 1);
  REQUIRE(book.pages.front().kind == PageKind::kTitle);
  const Rect& live = book.geometry.live;
  size_t placed = 0;
  for (const auto& page : book.pages) {
    if (page.kind != PageKind::kStory) continue;
    CHECK(page.rows.size() <= size_t(style.rowsPerPage));
    for (const auto& row : page.rows) {
      CHECK(row.y >= live.y - 1e-6);
      CHECK(row.y + row.height <= live.bottom() + 1e-6);
      for (size_t i = 1; i < row.panels.size(); ++i)
        CHECK(row.panels[i].scene == row.panels[0].scene);
      for (const auto& panel : row.panels) {
        CHECK(panel.rect.x >= live.x - 1e-6);
        CHECK(panel.rect.right() <= live.right() + 1e-6);
      }
      placed += row.panels.size();
    }
  }
  CHECK(placed == panels.panels.size());
  int scenesStarted = 0;
  for (const auto& page : book.pages) scenesStarted += static_cast<int>(page.scenesStarting.size());
  CHECK(scenesStarted == 6);
}

// Panels of the given types, scene by scene, as tall as the regular panel is.
PanelSet scenesOf(const std::vector<std::vector<PanelType>>& scenes) {
  PanelSet set;
  int n = 0;
  for (size_t s = 0; s < scenes.size(); ++s) {
    set.scenes.push_back(PanelScene{"Scene", "z", int(s) * 100, int(s) * 100 + 99});
    for (const PanelType type : scenes[s]) {
      Panel panel = makePanel("p" + std::to_string(n++), type, 537, 656);
      panel.scene = static_cast<int>(s);
      set.panels.push_back(panel);
    }
  }
  return set;
}

std::vector<size_t> rowSizes(const Book& book) {
  std::vector<size_t> sizes;
  forEachRow(book, [&](const BookRow& row) { sizes.push_back(row.panels.size()); });
  return sizes;
}

TEST_CASE("a scene's last panel is not left alone on its row") {
  const LayoutStyle style = styleNamed("classic");  // three a row
  using T = PanelType;
  const Book book = layout::layoutBook(
      scenesOf({{T::kNeutral, T::kNeutral, T::kNeutral, T::kNeutral}, {T::kNeutral, T::kNeutral}}),
      style, 1);
  CHECK(rowSizes(book) == std::vector<size_t>{2, 2, 2});
  forEachRow(book, [&](const BookRow& row) {
    for (const BookPanel& panel : row.panels) CHECK(panel.ratio == Approx(1.5));
  });
}

TEST_CASE("a scene of one panel completes its row with the next scene's panels") {
  const LayoutStyle style = styleNamed("classic");
  using T = PanelType;
  const Book book = layout::layoutBook(
      scenesOf({{T::kNeutral, T::kNeutral, T::kNeutral}, {T::kBig}, {T::kNeutral, T::kNeutral}}),
      style, 1);
  const std::vector<size_t> sizes = rowSizes(book);
  REQUIRE(sizes.size() == 2);
  CHECK(sizes[1] == 3);  // the lone panel and the next scene's two
  // The scene breaks are still recorded where they fall.
  CHECK(book.pages[1].scenesStarting == std::vector<int>{0, 1, 2});
  // Nobody is stretched past a B panel's widest.
  forEachRow(book, [&](const BookRow& row) {
    for (const BookPanel& panel : row.panels) CHECK(panel.ratio <= style.bigMax + 1e-9);
  });
}

TEST_CASE("a caption keeps a big exposition frame big") {
  const LayoutStyle style = styleNamed("classic");
  PanelSet set = scenesOf({{PanelType::kBig, PanelType::kNeutral, PanelType::kNeutral}});
  set.panels[0].balloons.push_back(
      Balloon{BalloonKind::kCaption, "", "In the courtyard…", Rect{10, 10, 200, 60}, {}, 0});
  const Book book = layout::layoutBook(set, style, 1);
  const BookPanel& first = book.pages[1].rows[0].panels[0];
  CHECK(first.type == PanelType::kBig);
  CHECK(first.ratio >= style.bigMin);
}

TEST_CASE("the last page is at least half full") {
  const LayoutStyle style = styleNamed("classic");  // four rows a page
  using T = PanelType;
  // Five rows of three: four on the first page would leave one on the last.
  const Book book = layout::layoutBook(scenesOf({std::vector<T>(15, T::kNeutral)}), style, 1);
  REQUIRE(book.pages.size() == 3);
  CHECK(book.pages[1].rows.size() == 3);
  CHECK(book.pages[2].rows.size() == 2);
  CHECK(book.pages[2].rows[0].y == Approx(book.geometry.live.y));
  // One page of one row: the row grows to half the page.
  const Book short1 = layout::layoutBook(scenesOf({std::vector<T>(3, T::kNeutral)}), style, 1);
  REQUIRE(short1.pages.size() == 2);
  const BookRow& row = short1.pages[1].rows.at(0);
  CHECK(row.height + style.gutter >= (short1.geometry.live.height + style.gutter) / 2 - 1e-6);
  for (const BookPanel& panel : row.panels) CHECK(panel.rect.height == Approx(row.height));
}

TEST_CASE("a page before the last is full: the rows it gave the last page, it grows back") {
  const LayoutStyle style = styleNamed("classic");  // four rows a page, three panels a row
  using T = PanelType;
  // Five rows: three panels, a big one and one more, three, three and two.
  std::vector<T> types(13, T::kNeutral);
  types[3] = T::kBig;
  const Book book = layout::layoutBook(scenesOf({types}), style, 1);
  REQUIRE(book.pages.size() == 3);
  const BookPage& full = book.pages[1];
  REQUIRE(rowSizes(book) == std::vector<size_t>{3, 2, 3, 3, 2});
  REQUIRE(full.rows.size() == 3);
  const BookRow& lastRow = full.rows.back();
  CHECK(lastRow.y + lastRow.height == Approx(book.geometry.live.bottom()));
  // The big panel's row took the most of the room.
  CHECK(full.rows[1].height > full.rows[0].height + 1);
  CHECK(full.rows[0].height > book.rowHeight);
  CHECK(full.rows[1].height <= 2 * book.rowHeight + 1e-6);
  for (const BookRow& row : full.rows)
    for (const BookPanel& panel : row.panels) CHECK(panel.rect.height == Approx(row.height));
}

TEST_CASE("a peak takes a tall row, alone, with the peak beside it or the panel before it") {
  const LayoutStyle style = styleNamed("classic");  // four rows a page, three panels a row
  using T = PanelType;
  PanelSet set = scenesOf({std::vector<T>(20, T::kNeutral)});
  set.panels[0].peak = true;  // the opening, alone
  set.panels[4].peak = true;  // a blow and its fall: side by side
  set.panels[5].peak = true;
  set.panels[7].peak = true;  // one panel before a pair: it shares the tall row with the first
  set.panels[8].peak = true;
  const Book book = layout::layoutBook(set, style, 1);
  std::vector<std::vector<std::string>> rows;
  std::vector<RowFit> fits;
  for (const BookPage& page : book.pages) {
    for (const BookRow& row : page.rows) {
      rows.emplace_back();
      for (const BookPanel& panel : row.panels) rows.back().push_back(panel.panel);
      fits.push_back(row.fit);
    }
  }
  REQUIRE(rows.size() >= 5);
  CHECK(rows[0] == std::vector<std::string>{"p0"});
  CHECK(rows[1] == std::vector<std::string>{"p1", "p2", "p3"});  // cut before the peak
  CHECK(rows[2] == std::vector<std::string>{"p4", "p5"});
  CHECK(rows[3] == std::vector<std::string>{"p6", "p7"});
  CHECK(rows[4].front() == "p8");  // the pair's second, in a row of the usual height
  CHECK(fits[0] == RowFit::kPeak);
  CHECK(fits[1] != RowFit::kPeak);
  CHECK(fits[2] == RowFit::kPeak);
  CHECK(fits[3] == RowFit::kPeak);
  CHECK(fits[4] != RowFit::kPeak);
  const BookPage& first = book.pages.at(1);
  REQUIRE(first.rows.size() == 2);  // the pair had no room left: it opens the next page
  const BookRow& opening = first.rows[0];
  CHECK(opening.height >= 2 * book.rowHeight + style.gutter - 1e-6);
  CHECK(opening.panels[0].rect.width == Approx(book.geometry.live.width));
  const BookRow& pair = book.pages.at(2).rows.at(0);
  CHECK(pair.height >= 2 * book.rowHeight + style.gutter - 1e-6);
  CHECK(pair.panels[0].rect.width == Approx(pair.panels[1].rect.width));
  // Every story page but the last is full, the last at least half.
  for (size_t p = 1; p < book.pages.size(); ++p) {
    const BookRow& last = book.pages[p].rows.back();
    const double bottom = last.y + last.height;
    if (p + 1 < book.pages.size()) CHECK(bottom == Approx(book.geometry.live.bottom()));
    CHECK(bottom - book.geometry.live.y >= (book.geometry.live.height - style.gutter) / 2 - 1e-6);
  }
}

TEST_CASE("the cover's art is the set's cover picture, not a story panel again") {
  const LayoutStyle style = styleNamed("classic");
  PanelSet panels = scenesOf({std::vector<PanelType>(6, PanelType::kNeutral)});
  Panel cover = makePanel("cover", PanelType::kBig, 537, 656);
  panels.cover = cover;
  const Book book = layout::layoutBook(panels, style, 1);
  REQUIRE(book.pages.front().kind == PageKind::kTitle);
  REQUIRE(book.pages.front().art.size() == 1);
  CHECK(book.pages.front().art.front().panel == "cover");
  for (const BookPage& page : book.pages)
    for (const BookRow& row : page.rows)
      for (const BookPanel& placed : row.panels) CHECK(placed.panel != "cover");
}

TEST_CASE("a panel far wider than its picture keeps three quarters of it, reaching past it") {
  Panel panel = makePanel("p", PanelType::kBig, 537, 656);
  const Rect pruned = layout::pruneToAspect(panel, 2.5);
  CHECK(pruned.height / 656 == Approx(537 / 2.5 / 656));  // pruning alone keeps a third
  const Rect kept = layout::pruneToAspect(panel, 2.5, 0.75);
  CHECK(kept.height == Approx(0.75 * 656));
  CHECK(kept.width / kept.height == Approx(2.5));
  CHECK(kept.x == Approx(-(kept.width - 537) / 2));  // as far past the picture on either side
  // A panel of the picture's own aspect is the picture.
  const Rect same = layout::pruneToAspect(panel, 537.0 / 656, 0.75);
  CHECK(same.width == Approx(537));
  CHECK(same.x == Approx(0));
}

TEST_CASE("with pictures rendered to cover their panels every panel keeps 60% of its picture") {
  for (const std::string name : {"classic", "a4", "manga", "pod"}) {
    LayoutStyle style = styleNamed(name);
    style.keepPicture = 0.75;
    const PanelSet panels = mixedPanels(120, 7);
    const Book book = layout::layoutBook(panels, style, 5);
    int placed = 0;
    for (const BookPage& page : book.pages) {
      std::vector<BookPanel> all = page.art;
      for (const BookRow& row : page.rows)
        all.insert(all.end(), row.panels.begin(), row.panels.end());
      for (const BookPanel& panel : all) {
        const Rect& c = panel.crop;
        const double w = std::min(800.0, c.right()) - std::max(0.0, c.x);
        const double h = std::min(600.0, c.bottom()) - std::max(0.0, c.y);
        INFO(name << " " << panel.panel << " ratio " << panel.ratio);
        CHECK(w * h / (800.0 * 600.0) >= 0.6 - 1e-9);
        ++placed;
      }
    }
    CHECK(placed > 120);
  }
}

TEST_CASE("a right-to-left book puts the first panel of a row at the right") {
  const Book book = layout::layoutBook(mixedPanels(40), styleNamed("manga"), 1);
  const BookRow& row = book.pages.at(1).rows.at(0);
  REQUIRE(row.panels.size() >= 2);
  CHECK(row.panels[0].rect.x > row.panels[1].rect.x);
  CHECK(row.panels[0].rect.right() == Approx(book.geometry.live.right()));
}

TEST_CASE("book.xml reads back as it was written") {
  const auto dir = testing::scratchDir("layout-roundtrip");
  const auto set =
      testing::makeSyntheticPanels(dir / "panels", {.panels = 20, .hostileText = true});
  Book book =
      layout::layoutBook(readPanelSet(dir / "panels" / "panels.xml"), styleNamed("manga"), 9);
  book.panelsFile = "panels/panels.xml";
  book.styleSheet = "manga";
  writeBook(book, dir / "book.xml");
  const Book again = readBook(dir / "book.xml");
  writeBook(again, dir / "again.xml");
  CHECK(readWholeFile(dir / "book.xml") == readWholeFile(dir / "again.xml"));
  CHECK(again.title == set.title);
  CHECK(again.geometry.rightToLeft);
}

TEST_CASE("a book short of its minimum pages ends with the cast, the end page and blank pages") {
  const auto dir = testing::scratchDir("layout-min-pages");
  PanelSet set = testing::makeSyntheticPanels(dir, {.panels = 8});
  // Two imps: one kind, one portrait; a figure too small to be made out gets none.
  set.cast.push_back({"imp-2", "monster", "imp"});
  set.panels[1].entities.push_back({"imp-2", Point{10, 10}, Rect{5, 5, 12, 20}});
  const StyleSheet sheet = StyleSheet::load("pod", {kStyles});
  const Book book = layout::layoutBook(set, layout::readLayoutStyle(sheet), 1);
  std::vector<PageKind> kinds;
  for (const BookPage& page : book.pages) {
    if (page.kind != PageKind::kTitle) kinds.push_back(page.kind);  // pod prints it apart
  }
  CHECK(kinds.size() == 24);
  const auto cast = std::find(kinds.begin(), kinds.end(), PageKind::kCast);
  REQUIRE(cast != kinds.end());
  CHECK(std::all_of(kinds.begin(), cast, [](PageKind k) { return k == PageKind::kStory; }));
  CHECK(*(cast + 1) == PageKind::kEnd);
  CHECK(std::all_of(cast + 2, kinds.end(), [](PageKind k) { return k == PageKind::kBlank; }));
  const BookPage& page = *std::find_if(book.pages.begin(), book.pages.end(),
                                       [](const BookPage& p) { return p.kind == PageKind::kCast; });
  std::vector<std::string> names;
  for (const BookPanel& portrait : page.art) {
    names.push_back(portrait.description);
    // Inside the live area, each cut from the picture at the portrait's aspect.
    CHECK(portrait.rect.x >= book.geometry.live.x - 0.01);
    CHECK(portrait.rect.right() <= book.geometry.live.right() + 0.01);
    CHECK(portrait.rect.bottom() <= book.geometry.live.bottom() + 0.01);
    CHECK(portrait.crop.width / portrait.crop.height ==
          Approx(portrait.rect.width / portrait.rect.height).epsilon(0.01));
  }
  CHECK(names == std::vector<std::string>{"Green", "Blue", "Imp", "Demon"});
  // The book reads back with its cast page.
  writeBook(book, dir / "book.xml");
  CHECK(readBook(dir / "book.xml").pages.size() == book.pages.size());
}

TEST_CASE("panels.xml reads back as it was written") {
  const auto dir = testing::scratchDir("panels-roundtrip");
  const PanelSet set = testing::makeSyntheticPanels(dir, {.panels = 12, .hostileText = true});
  const PanelSet again = readPanelSet(dir / "panels.xml");
  REQUIRE(again.panels.size() == set.panels.size());
  CHECK(again.title == set.title);
  CHECK(again.panels[5].balloons.size() == set.panels[5].balloons.size());
  REQUIRE(again.cast.size() == 4);
  CHECK(again.cast[2].id == "imp");
  CHECK(again.cast[2].role == "monster");
  writePanelSet(again, dir / "again.xml");
  CHECK(readWholeFile(dir / "panels.xml") == readWholeFile(dir / "again.xml"));
  PanelSet peaked = again;
  peaked.panels[3].peak = true;
  writePanelSet(peaked, dir / "peaked.xml");
  const PanelSet peakedAgain = readPanelSet(dir / "peaked.xml");
  CHECK(peakedAgain.panels[3].peak);
  CHECK_FALSE(peakedAgain.panels[2].peak);
}

TEST_CASE("the level's name goes from panels.xml to book.xml, and an absent one is none") {
  const auto dir = testing::scratchDir("layout-level-name");
  testing::makeSyntheticPanels(dir / "named",
                               {.panels = 4, .levelName = "Hydroelectric Plant & \"Dam\""});
  const PanelSet named = readPanelSet(dir / "named" / "panels.xml");
  CHECK(named.levelName == "Hydroelectric Plant & \"Dam\"");
  writeBook(layout::layoutBook(named, styleNamed("classic"), 1), dir / "named.xml");
  CHECK(readBook(dir / "named.xml").levelName == named.levelName);

  testing::makeSyntheticPanels(dir / "unnamed", {.panels = 4});
  const std::string xml = readWholeFile(dir / "unnamed" / "panels.xml");
  CHECK(xml.find("level-name") == std::string::npos);
  const PanelSet unnamed = readPanelSet(dir / "unnamed" / "panels.xml");
  CHECK(unnamed.levelName.empty());
  writeBook(layout::layoutBook(unnamed, styleNamed("classic"), 1), dir / "unnamed.xml");
  CHECK(readWholeFile(dir / "unnamed.xml").find("level-name") == std::string::npos);
  CHECK(readBook(dir / "unnamed.xml").levelName.empty());
}

TEST_CASE("an unknown attribute in book.xml is an error at its line with a suggestion") {
  const auto dir = testing::scratchDir("layout-bad");
  writeFileAtomically(
      dir / "book.xml",
      "<?xml version=\"1.0\"?>\n<book format=\"gamecomic-book\" version=\"1\" panels=\"p.xml\">\n"
      "<geometry width=\"400\" height=\"600\" live-x=\"10\" live-y=\"10\" live-width=\"380\" "
      "live-height=\"580\"/>\n"
      "<page kind=\"story\" nuber=\"1\"/>\n</book>\n");
  try {
    readBook(dir / "book.xml");
    FAIL("no error");
  } catch (const InputError& error) {
    CHECK(error.loc().line == 4);
    CHECK(std::string(error.what())
              .find("unknown attribute 'nuber' in <page> (did you mean 'number'?)") !=
          std::string::npos);
  }
}

TEST_CASE("a panels.xml of another version is refused") {
  const auto dir = testing::scratchDir("panels-version");
  writeFileAtomically(dir / "panels.xml", "<panels format=\"gamecomic-panels\" version=\"7\"/>\n");
  CHECK_THROWS_WITH(readPanelSet(dir / "panels.xml"),
                    Catch::Contains("panels.xml:1: panels format version 7 is not supported"));
}

TEST_CASE("a panel image path that leaves the panels folder is refused") {
  const auto dir = testing::scratchDir("panels-escape");
  writeFileAtomically(
      dir / "panels.xml",
      "<panels format=\"gamecomic-panels\" version=\"1\">\n"
      "<panel id=\"a\" image=\"../../etc/passwd\" width=\"10\" height=\"10\"/>\n</panels>\n");
  CHECK_THROWS_WITH(readPanelSet(dir / "panels.xml"),
                    Catch::Contains("panels.xml:2: image '../../etc/passwd'"));
}

TEST_CASE("every shipped style sheet loads, and the commands' help lists each") {
  std::vector<std::string> shipped;
  for (const auto& entry : std::filesystem::directory_iterator(kStyles))
    if (entry.path().extension() == ".toml") shipped.push_back(entry.path().stem().string());
  const std::vector<std::string> listed = styleNamesIn(kStyles);
  CHECK_THAT(listed, Catch::Matchers::UnorderedEquals(shipped));
  REQUIRE(!listed.empty());
  CHECK(listed.front() == "classic");
  for (const char* command : {"book", "render", "layout"}) {
    const testing::CommandResult help = testing::runCommand(
        "'" + testing::program().string() + "' " + std::string(command) + " --help");
    INFO(help.output);
    CHECK(help.output.find(join(listed, ", ")) != std::string::npos);
  }
  for (const std::string& name : listed) {
    INFO(name);
    const StyleSheet sheet = StyleSheet::load(name, {kStyles});
    CHECK(sheet.name() == name);
    CHECK_NOTHROW(layout::readLayoutStyle(sheet));
  }
}

TEST_CASE("a style sheet inherits what it extends and overrides key by key") {
  const LayoutStyle classic = styleNamed("classic");
  const LayoutStyle manga = styleNamed("manga");
  CHECK(manga.geometry.rightToLeft);
  CHECK(manga.geometry.grayscale);
  CHECK(manga.geometry.width == Approx(125 * 72 / 25.4));
  CHECK(manga.tries == classic.tries);  // inherited
  CHECK(manga.bigMax == classic.bigMax);
  CHECK(classic.geometry.width == Approx(6.625 * 72));
  CHECK(classic.geometry.bleed == Approx(9));
}

TEST_CASE("an unknown section in a style sheet is an error with its line and a suggestion") {
  CHECK_THROWS_WITH(StyleSheet::parse("extends = \"classic\"\n\n[layuot]\nrows-per-page = 3\n",
                                      "mine.toml", {kStyles}),
                    Catch::Contains("mine.toml:3: unknown key 'layuot' (did you mean 'layout'?)"));
}

TEST_CASE("an unknown key in a section is an error with its line and a suggestion") {
  const StyleSheet sheet =
      StyleSheet::parse("extends = \"classic\"\n[layout]\ngutter = \"2mm\"\npanels-per-rows = 3\n",
                        "mine.toml", {kStyles});
  CHECK_THROWS_WITH(
      layout::readLayoutStyle(sheet),
      Catch::Contains(
          "mine.toml:4: unknown key 'layout.panels-per-rows' (did you mean 'panels-per-row'?)"));
}

TEST_CASE("a bad length in a style sheet names the key and its line") {
  const StyleSheet sheet =
      StyleSheet::parse("[page]\nsize = \"A4\"\nbleed = \"3 mm\"\n", "mine.toml", {kStyles});
  CHECK_THROWS_WITH(layout::readLayoutStyle(sheet), Catch::Contains("mine.toml:3: 'page.bleed'"));
}

TEST_CASE("a bleed or slug larger than a page takes is refused at its line") {
  const StyleSheet bleed =
      StyleSheet::parse("[page]\nsize = \"A4\"\nbleed = \"100in\"\n", "mine.toml", {kStyles});
  CHECK_THROWS_WITH(
      layout::readLayoutStyle(bleed),
      Catch::StartsWith("mine.toml:3: 'page.bleed': '100in' is more than a page takes "
                        "(1in at most)"));
  const StyleSheet slug = StyleSheet::parse(
      "[page]\nsize = \"A4\"\nmarks = \"crop\"\nslug = \"2in\"\n", "mine.toml", {kStyles});
  CHECK_THROWS_WITH(layout::readLayoutStyle(slug), Catch::Contains("mine.toml:4: 'page.slug'"));
}

TEST_CASE("a safe margin wider than a page margin is refused at its line") {
  const StyleSheet sheet = StyleSheet::parse(
      "[page]\nsize = \"A4\"\nmargin = \"0.5in 0.25in\"\nsafe-margin = \"0.5in\"\n", "mine.toml",
      {kStyles});
  CHECK_THROWS_WITH(layout::readLayoutStyle(sheet),
                    Catch::StartsWith("mine.toml:4: 'page.safe-margin': the margins reach into"));
  const StyleSheet pod = StyleSheet::load("pod", {kStyles});
  CHECK(layout::readLayoutStyle(pod).geometry.safeMargin == 36);
}

TEST_CASE("style sheets that extend each other in a circle are refused") {
  const auto dir = testing::scratchDir("style-cycle");
  writeFileAtomically(dir / "a.toml", "extends = \"b.toml\"\n");
  writeFileAtomically(dir / "b.toml", "extends = \"a.toml\"\n");
  CHECK_THROWS_WITH(StyleSheet::load((dir / "a.toml").string(), {kStyles}),
                    Catch::Contains("in a circle"));
}

TEST_CASE("extending a style that does not exist names the nearest shipped one") {
  CHECK_THROWS_WITH(
      StyleSheet::parse("extends = \"clasic\"\n", "mine.toml", {kStyles}),
      Catch::Contains("mine.toml:1: no style sheet named 'clasic' (did you mean 'classic'?)"));
}

}  // namespace gamecomic
