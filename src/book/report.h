// The figures of one book (`gamecomic book --report`): how well its pictures show what they are
// about, as JSON.
#pragma once

#include <filesystem>
#include <string>

#include "layout/book.h"
#include "lettering/panel_set.h"

namespace gamecomic::book {

struct BookFigures {
  int frames = 0;                       // frames of the directing script
  int panels = 0;                       // panels laid out (continued text adds some)
  int pages = 0;
  double mainVisibleShare = 0;          // panels whose main entity is in the picture
  double balloonOverForeground = 0;     // share of balloon area that covers an entity
  double foregroundLostToPruning = 0;   // share of the foreground boxes' area cut off by the crops
};

// Measures a laid-out book from its panels (the entity masks are read from panelsDir).
BookFigures measureBook(const Book& book, const PanelSet& panels, const std::filesystem::path& panelsDir, int frames);

// {"book": …, "pov": …, "level": …, "frames": …, …}
std::string reportJson(const std::string& bookId, const Book& book, const BookFigures& figures);

}  // namespace gamecomic::book
