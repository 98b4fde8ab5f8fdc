// The layout stage (§8): panels into rows of equal height, rows into pages, images pruned to
// their panels.
//
//   Book book = layout::layoutBook(panels, layout::readLayoutStyle(sheet), seed);
#pragma once

#include <cstdint>
#include <vector>

#include "artifacts/book.h"
#include "artifacts/panel_set.h"
#include "core/random.h"
#include "layout/layout_style.h"

namespace gamecomic::layout {

// The widths of one row, in regular panel widths.
struct RowPlan {
  int count = 0;               // panels taken from the front of the window
  std::vector<double> ratios;  // one per panel taken
  RowFit fit = RowFit::kRegular;
};

// §8's greedy step: the row for the next panels (window: the types of at most k panels; a
// scene break may make it shorter). Uses rng only when the window holds a B panel. With
// everyPanel the row takes the whole window (regular sizes when nothing else fits).
// REQUIRES: !window.empty().
RowPlan planRow(const std::vector<PanelType>& window, const LayoutStyle& style, Rng& rng,
                bool everyPanel = false);

// The part of a width x height image shown in a panel of the given aspect (width / height):
// the largest window of that aspect, centred, moved only as far as needed to keep the
// foreground whole; it always holds every balloon, reaching past the image if it must.
// With keep above 0 the window keeps at least that share of the image's width and of its
// height, reaching past the image on the other side where the aspect needs more (for a
// picture rendered again to cover it, LayoutStyle::keepPicture).
Rect pruneToAspect(const Panel& panel, double aspect, double keep = 0);

// The whole book. panelsFile and styleSheet are recorded in it for the publisher.
Book layoutBook(const PanelSet& panels, const LayoutStyle& style, uint64_t seed);

}  // namespace gamecomic::layout
