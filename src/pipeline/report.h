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
  // Of the laid-out panels whose main entity is the point of view: the median share of the
  // crop its box fills, and the share of panels where that is under 0.04 (0 without any).
  double mainShareMedian = 0;
  double mainUnder4Share = 0;
  double darkPanelShare = 0;    // laid-out pictures, within their crops, of mean luminance < 0.18
  double soundOnShotShare = 1;  // laid-out panels of a shot that carry a sound effect
  // Per player seen (its id, in its colour's hue), the share of its pixels in the laid-out
  // pictures whose colour lies in its colour's hue; players of a colour without one are left out.
  std::map<std::string, double> playerHueShare;
  // The pages: the share of the live area that a story page's panels cover with the gutters
  // between them (each panel grown by half a gutter, within the live area), least of the story
  // pages before the last (1 with none), and of the last; the share of story pages with panels
  // of two sizes or more (differing by more than a tenth in width or height); and the panels
  // laid out right after a panel with the same picture.
  double storyPageFillLeast = 1;
  double lastPageFill = 0;
  double pagesWithTwoSizesShare = 0;
  int repeatedPictures = 0;
};

// A player of the session as the report knows it.
struct ReportPlayer {
  std::string id;
  int maskId = 0;     // its value in the panels' entity masks: its index among the entities + 1
  std::string color;  // its colour in the log ("blue")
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
  double killsWithShot = 1;       // of the kills told (shown by their shot, or by their fall: a
                                  // panel about the victim in the second after), those with a
                                  // panel of the shot: less than 1.5 s before the kill, the
                                  // killer and the victim in it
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
// A kill shown has its shot when a panel in the 1.5 s before it has the killer and the victim.
BeatCoverage measureBeats(const std::vector<KeyBeat>& beats, const Book& book,
                          const PanelSet& panels, int tickrate);

// Measures a laid-out book from its panels (the pictures and entity masks are read from
// panelsDir). A panel shows a shot when its description says its main entity fires ("Green
// fires the shotgun at the imp", as the director writes it). A picture's luminance is
// stylize::meanLuminance; a pixel is in a colour's hue when its HSV hue lies within 35 degrees
// of the colour's and its saturation is 0.15 or more.
BookFigures measureBook(const Book& book, const PanelSet& panels,
                        const std::filesystem::path& panelsDir, int frames,
                        const std::vector<ReportPlayer>& players = {});

// {"book": …, "pov": …, "level": …, "frames": …, …}
// With "truth": {"beats":…, "shown":…, "share":…, "kill": {"beats":…, "shown":…}, …} when coverage
// is given.
std::string reportJson(const std::string& bookId, const Book& book, const BookFigures& figures,
                       const std::optional<BeatCoverage>& coverage = std::nullopt);

}  // namespace gamecomic::pipeline
