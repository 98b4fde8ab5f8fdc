// The figures of one book (`gamecomic book --report`): how well its pictures show what they are
// about, as JSON.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "artifacts/book.h"
#include "artifacts/panel_set.h"
#include "artifacts/truth.h"

namespace gamecomic::pipeline {

struct BookFigures {
  int frames = 0;  // frames of the directing script
  int panels = 0;  // panels laid out (continued text adds some)
  int pages = 0;
  double mainVisibleShare = 0;         // panels whose main entity is in the picture
  double balloonOverForeground = 0;    // share of balloon area that covers an entity
  double foregroundLostToPruning = 0;  // share of the foreground boxes' area cut off by the crops
  int panelsWithNoEntity = 0;          // laid-out panels whose picture shows nobody and nothing
  double speakerInPictureShare = 1;    // balloons (not captions or sounds) whose speaker is seen
};

// How many of the point of view's key beats the book shows, by kind.
struct BeatCoverage {
  struct Count {
    int beats = 0;
    int shown = 0;
  };
  std::map<std::string, Count> byKind;  // every kind of keyBeatKinds()
  Count all;
  std::vector<bool> shown;        // per beat, in the order given
  double framesPerShownKill = 0;  // panels less than a second from a shown kill, on average
  double spanCovered = 0;         // share of the span from the first beat to the last that lies
                                  // between the book's first and last panel
  std::optional<double> shownAtNextLevel;  // of the beats shown here, the share the next
                                           // level's book shows too; unset without such a book
  double share() const { return all.beats ? static_cast<double>(all.shown) / all.beats : 1; }
};

// A beat is shown when a story panel of the book shows it:
// - a line said: a balloon of the player's carries those words (or a piece of them, when the
//   line goes on over several panels);
// - a kill, a death, a power-up: a panel less than a second from the beat's tick has the other
//   party (victim, killer, power-up), or for a suicide the player, in its picture, as the
//   panel's entity ids (from the id buffer) say.
BeatCoverage measureBeats(const std::vector<KeyBeat>& beats, const Book& book,
                          const PanelSet& panels, int tickrate);

// Measures a laid-out book from its panels (the entity masks are read from panelsDir).
BookFigures measureBook(const Book& book, const PanelSet& panels,
                        const std::filesystem::path& panelsDir, int frames);

// {"book": …, "pov": …, "level": …, "frames": …, …}
// With "truth": {"beats":…, "shown":…, "share":…, "kill": {"beats":…, "shown":…}, …} when coverage
// is given.
std::string reportJson(const std::string& bookId, const Book& book, const BookFigures& figures,
                       const std::optional<BeatCoverage>& coverage = std::nullopt);

}  // namespace gamecomic::pipeline
