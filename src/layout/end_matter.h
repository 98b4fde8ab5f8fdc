// The pages after the story of a printed book that must reach a page count (a print shop's
// minimum): the cast, as comics print it at the back.
#pragma once

#include <optional>

#include "artifacts/book.h"
#include "artifacts/panel_set.h"
#include "layout/layout_style.h"

namespace gamecomic::layout {

// The cast page: a portrait of each player and of each kind of monster the panels show, cut
// from the panel that shows it largest and whole, with its name under it; the players first
// (the point of view leading), then the monsters seen most. Nobody seen too small to be made
// out gets a portrait; nullopt when nobody is left.
std::optional<BookPage> castPage(const PanelSet& panels, const LayoutStyle& style);

}  // namespace gamecomic::layout
