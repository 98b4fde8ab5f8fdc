// The book artifact (book.xml, docs/formats/book.md): what `gamecomic layout` writes and
// `gamecomic publish` reads. Lengths are PostScript points (1/72 in) in page coordinates: the
// origin at the top left corner of the trimmed page, y down; the bleed lies outside [0, width].
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "artifacts/panel_set.h"

namespace gamecomic {

inline constexpr int kBookFormatVersion = 1;

struct PageGeometry {
  double width = 477;   // trimmed page, points (6.625 in)
  double height = 738;  // 10.25 in
  double bleed = 9;     // beyond the trim on every side
  double slug = 0;      // beyond the bleed, for crop marks; 0 without marks
  Rect live;            // the live area, where panels and balloons go
  bool cropMarks = false;
  bool rightToLeft = false;
  bool grayscale = false;
  // Print on demand: the bleed only on the top, the bottom and the edge away from the spine
  // (the right of a right-hand page), and the cover a PDF of its own (back, spine, front).
  bool outsideBleed = false;
  bool separateCover = false;
  double paperThickness = 0.002252 * 72;  // points a page adds to the spine
  // A print shop's safe margin: nothing but art this close to the trim (folios included);
  // 0 for none.
  double safeMargin = 0;

  double mediaWidth() const { return width + (outsideBleed ? 1 : 2) * bleed + 2 * slug; }
  double mediaHeight() const { return height + 2 * (bleed + slug); }
  // The trimmed page's left edge on the sheet of the PDF's page `index` (0-based): the first
  // page is a right-hand page, or a left-hand one in a right-to-left book.
  double trimLeft(size_t index) const {
    const bool bleedOnLeft = !outsideBleed || ((index % 2 == 0) == rightToLeft);
    return slug + (bleedOnLeft ? bleed : 0);
  }
};

// A panel placed on a page.
struct BookPanel {
  std::string panel;  // the panel's id in panels.xml
  PanelType type = PanelType::kNeutral;
  double ratio = 1;               // width in regular panel widths (1 = regular)
  Rect rect;                      // where it is drawn, page coordinates
  Rect crop;                      // the part of the image shown, image pixels; may reach outside
                                  // the image where balloons had to be kept (filled with paper)
  std::vector<Balloon> balloons;  // in page coordinates, font size in points
  int scene = 0;
  std::string description;
};

enum class RowFit {
  kRegular,   // no B in the next k panels: k panels at regular size
  kExpanded,  // B/S ratios drawn at random, the filler absorbing the rest
  kFallback,  // no solution after the tries: regular sizes
  kShort,     // fewer than k panels (a scene or the book ends): B and N panels stretched to
              // fill the row (S only when there is neither), F at its size
  kPeak,      // the director's peak: a row of two rows' height, the peak alone across it or
              // two peak panels side by side
};

struct BookRow {
  double y = 0;
  double height = 0;
  RowFit fit = RowFit::kRegular;
  std::vector<BookPanel> panels;  // in reading order
};

// The title page (the cover), story pages, and the pages that pad a printed book to its
// page count: the cast (portraits, art panels named by their descriptions), an end page with
// the book's details, then blank pages.
enum class PageKind { kTitle, kStory, kEnd, kBlank, kCast };

struct BookPage {
  PageKind kind = PageKind::kStory;
  int number = 0;                   // printed folio; 0 for none (the title page)
  std::string label;                // PDF page label: "Cover", "1", "2"...
  std::vector<int> scenesStarting;  // scene indices whose first panel is on this page
  std::vector<BookRow> rows;
  // The title page's cover art, then, for a cover printed apart, the back cover's picture (in
  // the back's own page coordinates); the cast page's portraits.
  std::vector<BookPanel> art;
};

struct Book {
  std::string panelsFile;  // panels.xml, relative to the book's folder (or absolute)
  std::string styleSheet;  // the style sheet it was laid out with (name or path)
  uint64_t seed = 1;
  std::string title;
  std::string session;
  std::string map;
  std::string levelName;  // the map's name in its WAD, from panels.xml; empty: none
  std::string pov;
  std::string povName;
  int levelOfDetail = 0;
  std::string date;  // the session's date from panels.xml; may be empty
  PageGeometry geometry;
  int panelsPerRow = 4;
  double regularWidth = 0;  // one unit of the row, gutter included
  double gutter = 0;
  double rowHeight = 0;
  std::vector<PanelScene> scenes;
  std::vector<BookPage> pages;
};

// Reads book.xml; strict, InputError with file:line on anything wrong.
Book readBook(const std::filesystem::path& path);
// Writes book.xml atomically, canonical (same book, same bytes).
void writeBook(const Book& book, const std::filesystem::path& path);

const char* rowFitName(RowFit fit);

}  // namespace gamecomic
