// The figures of one book (`gamecomic book --report`): how well its pictures show what they are
// about, as JSON.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "director/directing.h"
#include "layout/book.h"
#include "lettering/panel_set.h"
#include "sim/truth.h"

namespace gamecomic::book {

struct BookFigures {
  int frames = 0;                       // frames of the directing script
  int panels = 0;                       // panels laid out (continued text adds some)
  int pages = 0;
  double mainVisibleShare = 0;          // panels whose main entity is in the picture
  double balloonOverForeground = 0;     // share of balloon area that covers an entity
  double foregroundLostToPruning = 0;   // share of the foreground boxes' area cut off by the crops
};

// How many of the point of view's key beats the book shows, by kind.
struct BeatCoverage {
  struct Count {
    int beats = 0;
    int shown = 0;
  };
  std::map<std::string, Count> byKind;  // every kind of sim::keyBeatKinds()
  Count all;
  double share() const { return all.beats ? static_cast<double>(all.shown) / all.beats : 1; }
};

// A beat is shown when the script tells it:
// - a conversation line: a frame has a balloon of the player's with the same words;
// - a kill, a death, a power-up: a frame within a second of the beat's tick has the other party
//   (victim, killer, power-up) as its main or a secondary entity, or, when the other party is
//   the player itself, has the player in it.
BeatCoverage measureBeats(const std::vector<sim::KeyBeat>& beats, const director::DirectingScript& script);

// Measures a laid-out book from its panels (the entity masks are read from panelsDir).
BookFigures measureBook(const Book& book, const PanelSet& panels, const std::filesystem::path& panelsDir, int frames);

// {"book": …, "pov": …, "level": …, "frames": …, …}
// With "truth": {"beats":…, "shown":…, "share":…, "kill": {"beats":…, "shown":…}, …} when coverage is
// given.
std::string reportJson(const std::string& bookId, const Book& book, const BookFigures& figures,
                       const std::optional<BeatCoverage>& coverage = std::nullopt);

}  // namespace gamecomic::book
