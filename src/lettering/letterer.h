// Lettering (paper §7, Figure 9): sizes a balloon from its text, places it left or right of
// the speaker's head (alternating between speakers from one panel to the next), away from
// every entity, the other balloons and the image border, with a tail to the mouth; tails never
// cross and reading order is speech order. Text that does not fit goes on in the next,
// equivalent frame. The result is geometry and text (Balloon), drawn later by the publisher,
// so the words stay real text.
//
//   Letterer letterer(options);
//   for (const std::string& w : letterer.warnings()) warn(w);
//   LetteredPanel lettered = letterer.letterPanel(view, utterances);
//   // lettered.carriedOver goes into the next, equivalent frame
#pragma once

#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "artifacts/panel_set.h"
#include "core/strict_toml.h"
#include "lettering/text_measure.h"

namespace gamecomic::lettering {

enum class ReadingDirection { kLeftToRight, kRightToLeft };

// How balloons are lettered and placed. Lengths are image pixels unless said otherwise.
struct LetteringOptions {
  TextStyle text;            // balloons, captions and thoughts
  double soundScale = 2.2;   // sound effects are lettered this much larger
  double shoutScale = 1.15;  // and shouts a little larger
  // The publisher fits the text into this share of the balloon's box (its ellipse); the
  // letterer sizes boxes so that it does.
  double speechInner = 0.74;
  double shoutInner = 0.62;
  double captionPadding = 0.45;  // of the font size, around a caption's text
  ReadingDirection direction = ReadingDirection::kLeftToRight;

  // [placement]
  double maxWidth = 0.5;          // a balloon's box at most this share of the image width
  double maxHeight = 0.38;        // and of its height
  double margin = 0.02;           // kept free at the image border, share of the width
  double gap = 0.012;             // kept between balloons, share of the width
  double shape = 1.7;             // the balloon box's width over height aimed for
  double foregroundWeight = 100;  // cost of covering the foreground (share of the balloon)
  double distanceWeight = 4;      // cost of the distance to the speaker (share of the diagonal)
  double sideWeight = 0.4;        // cost of the side not asked for
  double belowWeight = 4;         // cost of a balloon lower than the head (share of height)
  double orderWeight = 8;         // cost of breaking the reading order
  // A balloon after the first that could only cover more than this share of foreground, or
  // only break the reading order, goes on in the next frame instead.
  double maxCover = 0.03;
};

// Reads a style sheet's [placement] table into options (leaves text and direction, which
// come from [lettering] and [page]). Unknown keys are left for the caller's finish().
void readPlacementOptions(StrictTable& table, LetteringOptions& options);

// One thing said, thought, captioned or sounded in a panel.
struct Utterance {
  BalloonKind kind = BalloonKind::kSpeech;
  std::string speaker;  // entity id; for a sound effect, its source (may be empty)
  std::string text;
  bool closing = false;  // a caption that closes the book ("THE END"): where reading ends, in
                         // the picture's last corner
};

// What the letterer knows of a panel.
struct PanelView {
  int width = 0;
  int height = 0;
  cv::Mat foreground;                 // 8-bit, non-zero where an entity is; may be empty
  std::vector<PanelEntity> entities;  // speakers are looked up here by id
};

struct LetteredPanel {
  std::vector<Balloon> balloons;       // in reading order = speech order
  std::vector<Utterance> carriedOver;  // what did not fit: for the next, equivalent frame
};

// A word, or one character of a word too long for a balloon, as speech is split.
struct SpeechToken {
  std::string text;
  bool spaceBefore = false;  // joined to the previous token with a space
};

class Letterer {
 public:
  explicit Letterer(LetteringOptions options);

  // A requested font family that is missing, named with what was loaded instead.
  const std::vector<std::string>& warnings() const { return warnings_; }

  // The balloon box for a text (its width and height; x and y are 0) and the font size.
  Balloon sizeBalloon(const Utterance& utterance) const;

  // Splits an utterance's text into pieces that each fit one balloon in a panel of the size,
  // every word kept, in order; breaks after a sentence where one is near. One piece when it
  // all fits.
  std::vector<std::string> splitSpeech(const Utterance& utterance, int width, int height) const;

  // Places the utterances of one panel, in speech order (empty ones are skipped). What does
  // not fit (too long for one balloon, or no room left) is carried over, in order, with every
  // later utterance. The first balloon of a panel is always placed, so lettering the carried
  // over text frame after frame comes to an end.
  // Remembers each speaker's side, so that sides alternate between speakers across panels.
  LetteredPanel letterPanel(const PanelView& view, const std::vector<Utterance>& utterances);

  // Forgets the sides given so far (a new scene).
  void resetSides() { sides_.clear(); }

 private:
  // Token ranges [begin, end) of tokens_, one a piece.
  std::vector<std::pair<size_t, size_t>> splitPieces(const Utterance& utterance, int width,
                                                     int height) const;
  TextStyle styleFor(BalloonKind kind) const;
  // The style an utterance is lettered in within a width x height panel: its kind's, except
  // that a shout too big to fit whole comes down toward the speech size (its spiky balloon
  // still says it is shouted) before it is split over two pictures.
  TextStyle styleIn(const Utterance& utterance, int width, int height) const;

  LetteringOptions options_;
  TextMeasurer measurer_;
  std::vector<std::string> warnings_;
  std::map<std::string, int> sides_;         // speaker -> -1 left, +1 right
  mutable std::vector<SpeechToken> tokens_;  // of the last split
};

}  // namespace gamecomic::lettering
