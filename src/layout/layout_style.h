// What the layout stage reads from a style sheet: the [page] and [layout] sections.
#pragma once

#include <string>

#include "artifacts/book.h"
#include "core/style_sheet.h"

namespace gamecomic::layout {

struct LayoutStyle {
  PageGeometry geometry;  // trim, bleed, live area, marks, direction
  int panelsPerRow = 4;   // k: a row is k regular panels long (§8)
  int rowsPerPage = 4;    // rows of equal height per page
  double gutter = 9;      // points between panels and rows
  double bigMin = 1.2;    // B expansion ratio range
  double bigMax = 2.0;
  double smallMin = 0.7;  // S condensation ratio range
  double smallMax = 1.0;
  double neutralMin = 0.7;  // how far N panels may give or take to make a row fit
  double neutralMax = 2.0;
  int tries = 8;               // random draws per row before falling back to regular sizes
  bool sceneStartsRow = true;  // a new scene begins on a new row
  bool titlePage = true;       // a title page before the story
  bool pageNumbers = true;     // folios on story pages
  int padPagesTo = 1;  // the printed pages a multiple of this: an end page, then blank pages
  int minPages = 0;    // the printed pages at least this many: the cast, the end, blank pages
  // Not a style key: the share of a picture's width and height a panel keeps at least when
  // its aspect differs from the picture's, the rest of the panel reaching past the picture.
  // 0 (pruning only) unless the caller renders pictures again to cover the panels
  // (`gamecomic book` does, panels::addPrints).
  double keepPicture = 0;
};

// Reads [page] and [layout]; InputError for a bad or unknown key.
LayoutStyle readLayoutStyle(const StyleSheet& sheet);

}  // namespace gamecomic::layout
