// Lettering: balloons fit the panel, avoid each other and the foreground, keep reading
// order, split long speech without losing a word, and lay out every script.
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "core/error.h"
#include "core/strict_toml.h"
#include "lettering/letterer.h"
#include "lettering/panel_entities.h"
#include "stylize/stylize.h"
#include "stylize/synthetic_frame.h"

using namespace gamecomic;
using namespace gamecomic::lettering;

namespace {

constexpr int kWidth = 1024;
constexpr int kHeight = 768;

// A figure standing in the panel: its box filled in the mask, head at the top centre.
PanelEntity stand(cv::Mat& mask, const std::string& id, int x, int y, int width, int height) {
  cv::rectangle(mask, cv::Rect(x, y, width, height), cv::Scalar(255), cv::FILLED);
  PanelEntity entity;
  entity.id = id;
  entity.box = Rect{double(x), double(y), double(width), double(height)};
  entity.head = Point{x + width / 2.0, y + height * 0.06};
  return entity;
}

// A panel of the test size with no one in it yet.
PanelView emptyView() {
  PanelView view;
  view.width = kWidth;
  view.height = kHeight;
  view.foreground = cv::Mat::zeros(kHeight, kWidth, CV_8U);
  return view;
}

PanelView twoSpeakers() {
  PanelView view = emptyView();
  view.entities.push_back(stand(view.foreground, "green", 250, 330, 140, 380));
  view.entities.push_back(stand(view.foreground, "blue", 620, 360, 140, 360));
  return view;
}

double overlapArea(const Rect& a, const Rect& b) {
  const double w = std::min(a.right(), b.right()) - std::max(a.x, b.x);
  const double h = std::min(a.bottom(), b.bottom()) - std::max(a.y, b.y);
  return w > 0 && h > 0 ? w * h : 0;
}

// Foreground pixels under a balloon's ellipse (its box for captions).
int coveredPixels(const cv::Mat& foreground, const Balloon& balloon) {
  cv::Mat shape = cv::Mat::zeros(foreground.size(), CV_8U);
  const Rect& b = balloon.box;
  if (balloon.kind == BalloonKind::kCaption || balloon.kind == BalloonKind::kSound) {
    cv::rectangle(shape, cv::Rect(int(b.x), int(b.y), int(b.width), int(b.height)), cv::Scalar(255),
                  cv::FILLED);
  } else {
    cv::ellipse(shape, cv::Point(int(b.x + b.width / 2), int(b.y + b.height / 2)),
                cv::Size(int(b.width / 2), int(b.height / 2)), 0, 0, 360, cv::Scalar(255),
                cv::FILLED);
  }
  cv::Mat both;
  cv::bitwise_and(shape, foreground, both);
  return cv::countNonZero(both);
}

bool inside(const Rect& box, int width, int height) {
  return box.x >= 0 && box.y >= 0 && box.right() <= width && box.bottom() <= height;
}

std::vector<std::string> wordsOf(const std::string& text) {
  std::vector<std::string> words;
  std::istringstream in(text);
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

LetteringOptions defaults() { return LetteringOptions{}; }

}  // namespace

TEST_CASE("a conversation's balloons stay inside the image, apart, and off the foreground") {
  Letterer letterer(defaults());
  const PanelView view = twoSpeakers();
  std::vector<Utterance> said = {{BalloonKind::kSpeech, "green", "Cover me, I am going in!"},
                                 {BalloonKind::kSpeech, "blue", "Go! I have got your back."},
                                 {BalloonKind::kShout, "green", "Imp on the left!"}};
  std::vector<std::string> texts;
  for (int frame = 0; frame < 3 && !said.empty(); ++frame) {
    const LetteredPanel lettered = letterer.letterPanel(view, said);
    REQUIRE_FALSE(lettered.balloons.empty());
    for (size_t i = 0; i < lettered.balloons.size(); ++i) {
      const Balloon& balloon = lettered.balloons[i];
      INFO("frame " << frame << " balloon " << i << " at " << balloon.box.x << "," << balloon.box.y
                    << " " << balloon.box.width << "x" << balloon.box.height);
      CHECK(inside(balloon.box, kWidth, kHeight));
      CHECK(coveredPixels(view.foreground, balloon) == 0);
      REQUIRE(balloon.tail.has_value());
      CHECK(balloon.fontSize > 0);
      for (size_t j = 0; j < i; ++j) {
        CHECK(overlapArea(balloon.box, lettered.balloons[j].box) == 0);
      }
      texts.push_back(balloon.text);
    }
    said = lettered.carriedOver;
  }
  CHECK(said.empty());
  CHECK(texts == std::vector<std::string>{"Cover me, I am going in!", "Go! I have got your back.",
                                          "Imp on the left!"});
}

TEST_CASE("each tail ends at its speaker's mouth and no two tails cross") {
  Letterer letterer(defaults());
  const PanelView view = twoSpeakers();
  const LetteredPanel lettered =
      letterer.letterPanel(view, {{BalloonKind::kSpeech, "blue", "Where did it go?"},
                                  {BalloonKind::kSpeech, "green", "Behind the pillar."}});
  REQUIRE(lettered.balloons.size() == 2);
  for (const Balloon& balloon : lettered.balloons) {
    REQUIRE(balloon.tail.has_value());
    const PanelEntity& speaker = balloon.speaker == "green" ? view.entities[0] : view.entities[1];
    CHECK(std::fabs(balloon.tail->x - speaker.head.x) < 1);
    CHECK(balloon.tail->y > speaker.box.y);
    CHECK(balloon.tail->y < speaker.box.y + speaker.box.height * 0.25);
  }
  // The tails as segments from the balloon's centre toward the tip: they must not cross.
  auto side = [](Point a, Point b, Point p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
  };
  const Balloon& a = lettered.balloons[0];
  const Balloon& b = lettered.balloons[1];
  const Point a0{a.box.x + a.box.width / 2, a.box.y + a.box.height / 2};
  const Point b0{b.box.x + b.box.width / 2, b.box.y + b.box.height / 2};
  const bool crossing = (side(a0, *a.tail, b0) > 0) != (side(a0, *a.tail, *b.tail) > 0) &&
                        (side(b0, *b.tail, a0) > 0) != (side(b0, *b.tail, *a.tail) > 0);
  CHECK_FALSE(crossing);
}

TEST_CASE("balloons read in speech order, left to right and top to bottom") {
  Letterer letterer(defaults());
  const PanelView view = twoSpeakers();
  // The speaker on the right talks first: their balloon must still be read first.
  const LetteredPanel lettered = letterer.letterPanel(
      view,
      {{BalloonKind::kSpeech, "blue", "You first."}, {BalloonKind::kSpeech, "green", "No, you."}});
  REQUIRE(lettered.balloons.size() == 2);
  const Rect& first = lettered.balloons[0].box;
  const Rect& second = lettered.balloons[1].box;
  const bool below = second.y >= first.bottom() - 0.25 * std::min(first.height, second.height);
  const bool rightOf = second.x + second.width / 2 > first.x + first.width / 2 &&
                       second.y > first.y - 0.25 * first.height;
  CHECK((below || rightOf));
}

TEST_CASE("a manga panel reads its balloons right to left") {
  LetteringOptions options;
  options.direction = ReadingDirection::kRightToLeft;
  Letterer letterer(options);
  PanelView view = twoSpeakers();
  const LetteredPanel lettered = letterer.letterPanel(
      view,
      {{BalloonKind::kSpeech, "green", "Left one first?"}, {BalloonKind::kSpeech, "blue", "No."}});
  REQUIRE(lettered.balloons.size() == 2);
  const Rect& first = lettered.balloons[0].box;
  const Rect& second = lettered.balloons[1].box;
  const bool below = second.y >= first.bottom() - 0.25 * std::min(first.height, second.height);
  const bool leftOf = second.x + second.width / 2 < first.x + first.width / 2;
  CHECK((below || leftOf));
}

TEST_CASE("sides alternate between speakers from one frame to the next") {
  Letterer letterer(defaults());
  PanelView view = emptyView();
  view.entities.push_back(stand(view.foreground, "green", 440, 300, 150, 420));
  PanelView other = view;
  other.entities[0].id = "blue";
  const Balloon first =
      letterer.letterPanel(view, {{BalloonKind::kSpeech, "green", "Did you hear that?"}})
          .balloons.at(0);
  const Balloon second =
      letterer.letterPanel(other, {{BalloonKind::kSpeech, "blue", "Hear what?"}}).balloons.at(0);
  const double head = view.entities[0].head.x;
  CHECK(first.box.x + first.box.width / 2 < head);
  CHECK(second.box.x + second.box.width / 2 > head);
}

TEST_CASE("a balloon covers no foreground in a crowded panel that still has room") {
  Letterer letterer(defaults());
  PanelView view = emptyView();
  // Entities fill the bottom two thirds; the top strip is free.
  view.entities.push_back(stand(view.foreground, "green", 60, 260, 260, 508));
  view.entities.push_back(stand(view.foreground, "imp", 380, 280, 260, 488));
  view.entities.push_back(stand(view.foreground, "blue", 700, 250, 260, 518));
  const LetteredPanel lettered =
      letterer.letterPanel(view, {{BalloonKind::kSpeech, "imp", "Grr!"},
                                  {BalloonKind::kCaption, "", "Meanwhile, in the courtyard"}});
  REQUIRE(lettered.balloons.size() == 2);
  for (const Balloon& balloon : lettered.balloons) {
    CHECK(coveredPixels(view.foreground, balloon) == 0);
    CHECK(inside(balloon.box, kWidth, kHeight));
  }
  CHECK(lettered.balloons[1].kind == BalloonKind::kCaption);
  CHECK_FALSE(lettered.balloons[1].tail.has_value());
  CHECK(lettered.balloons[1].speaker.empty());
}

TEST_CASE("the words that close a book sit in the corner where reading ends") {
  Letterer letterer(defaults());
  PanelView view = emptyView();
  const LetteredPanel lettered =
      letterer.letterPanel(view, {{BalloonKind::kCaption, "", "In all, Green downed 3 foes."},
                                  {BalloonKind::kCaption, "", "THE END", true}});
  REQUIRE(lettered.balloons.size() == 2);
  const Rect& tally = lettered.balloons[0].box;
  const Rect& end = lettered.balloons[1].box;
  CHECK(tally.y < kHeight / 2.0);  // a caption opens at the top left
  CHECK(tally.x < kWidth / 2.0);
  CHECK(end.y > kHeight / 2.0);  // the last words at the bottom right
  CHECK(end.x > kWidth / 2.0);
}

TEST_CASE("balloon boxes are wider than tall, with every line inside the box") {
  Letterer letterer(defaults());
  for (const std::string text :
       {"Hi!", "Cover me!", "We should split up and search the whole base for the blue key."}) {
    const Balloon sized = letterer.sizeBalloon({BalloonKind::kSpeech, "green", text});
    INFO(text << ": " << sized.box.width << "x" << sized.box.height);
    CHECK(sized.box.width >= sized.box.height);
    CHECK(sized.box.width / sized.box.height < 3.5);
  }
}

TEST_CASE("the text fits its balloon's inner box at the balloon's font size") {
  // The publisher wraps the text at the inner share of the box (the whole box less padding
  // for captions) and shrinks the font until it fits: at the letterer's size it must fit.
  const LetteringOptions options;
  Letterer letterer(options);
  TextMeasurer measurer;
  for (const Utterance& u : std::vector<Utterance>{
           {BalloonKind::kSpeech, "green", "We should split up and search the base."},
           {BalloonKind::kShout, "green", "Run!"},
           {BalloonKind::kWhisper, "blue", "Quiet, it is right behind the door."},
           {BalloonKind::kThought, "blue", "Where did everybody go?"},
           {BalloonKind::kCaption, "", "Meanwhile, at the start of MAP07"}}) {
    const Balloon sized = letterer.sizeBalloon(u);
    TextStyle style = options.text;
    style.size = sized.fontSize;
    const bool caption = u.kind == BalloonKind::kCaption;
    const double inner = caption                         ? 1.0
                         : u.kind == BalloonKind::kShout ? options.shoutInner
                                                         : options.speechInner;
    const double pad = caption ? options.captionPadding * sized.fontSize : 0;
    const TextBlock block = measurer.measure(u.text, style, sized.box.width * inner - 2 * pad);
    INFO(u.text);
    CHECK(block.height <= sized.box.height * inner - 2 * pad + 0.01);
    CHECK(block.width <= sized.box.width * inner - 2 * pad + 0.01);
  }
}

TEST_CASE("a balloon is at least as wide as its longest word, so no word is split") {
  const LetteringOptions options;
  Letterer letterer(options);
  TextMeasurer measurer;
  for (const std::string text : {"Scratch one shotgun guy!", "No promises!", "Unbelievable.",
                                 "Watch out, Green, a heavy weapon dude!"}) {
    const Balloon sized = letterer.sizeBalloon({BalloonKind::kSpeech, "green", text});
    TextStyle style = options.text;
    style.size = sized.fontSize;
    for (const std::string& word : wordsOf(text)) {
      INFO(text << ": " << word);
      CHECK(measurer.measure(word, style, -1).width <=
            sized.box.width * options.speechInner + 0.01);
    }
  }
}

TEST_CASE("in a small panel a long word gets smaller letters rather than being cut") {
  Letterer letterer(defaults());
  for (const auto& [kind, text] : std::vector<std::pair<BalloonKind, std::string>>{
           {BalloonKind::kSpeech, "Watch out, Green, a zombieman!"},
           {BalloonKind::kShout, "Shotgun guy ahead!"}}) {
    const std::vector<std::string> words = wordsOf(text);
    for (const int width : {400, 512, 640, 1024}) {
      INFO("panel width " << width);
      for (const std::string& piece :
           letterer.splitSpeech({kind, "green", text}, width, width * 3 / 4)) {
        for (const std::string& word : wordsOf(piece)) {
          INFO(piece);
          CHECK(std::find(words.begin(), words.end(), word) != words.end());
        }
      }
    }
  }
}

TEST_CASE("a long word widens its balloon instead of shrinking the letters, a whisper's too") {
  // The classic style's panel: 537 pixels wide, letters of 33. "EXTRAORDINARY!" is wider than a
  // balloon of half the panel leaves for words.
  LetteringOptions options;
  options.text.size = 33;
  Letterer letterer(options);
  PanelView view;
  view.width = 537;
  view.height = 656;
  for (const BalloonKind kind :
       {BalloonKind::kSpeech, BalloonKind::kShout, BalloonKind::kWhisper}) {
    const LetteredPanel lettered =
        letterer.letterPanel(view, {{kind, "green", "That was extraordinary!"}});
    REQUIRE(lettered.balloons.size() == 1);
    const Balloon& balloon = lettered.balloons[0];
    INFO(static_cast<int>(kind));
    CHECK(balloon.text == "That was extraordinary!");
    CHECK(balloon.fontSize >= 33);  // a shout's letters come down to the speech size at most
    CHECK(balloon.box.width > options.maxWidth * view.width);
    CHECK(inside(balloon.box, view.width, view.height));
  }
}

TEST_CASE("a long speech is split across frames with every word kept in order") {
  Letterer letterer(defaults());
  const std::string speech =
      "Listen carefully. The exit is behind the blue door at the far end of the courtyard, "
      "past the two imps and the barrels. I will go left and draw their fire while you run "
      "for the door. Do not stop for anything, not even the shotgun shells on the crates. "
      "When you get there, wait for me and keep the door open.";
  const std::vector<std::string> pieces =
      letterer.splitSpeech({BalloonKind::kSpeech, "green", speech}, 640, 480);
  REQUIRE(pieces.size() >= 2);
  std::vector<std::string> words;
  for (const std::string& piece : pieces) {
    const Balloon sized = letterer.sizeBalloon({BalloonKind::kSpeech, "green", piece});
    CHECK(sized.box.width <= 0.5 * 640 + 1e-9);
    CHECK(sized.box.height <= 0.38 * 480 + 1e-9);
    for (const std::string& word : wordsOf(piece)) words.push_back(word);
  }
  CHECK(words == wordsOf(speech));
}

TEST_CASE("text that does not fit goes on in the next, equivalent frame") {
  Letterer letterer(defaults());
  const PanelView view = twoSpeakers();
  std::vector<Utterance> said = {
      {BalloonKind::kSpeech, "green",
       "Listen carefully. The exit is behind the blue door at the far end of the courtyard, "
       "past the two imps and the barrels. I will go left and draw their fire while you run "
       "for the door, and do not stop for anything at all."},
      {BalloonKind::kSpeech, "blue", "Got it."}};
  std::vector<std::string> words;
  std::vector<std::string> speakers;
  std::vector<bool> continues;  // green's balloons: each but its last goes on in the next
  int frames = 0;
  while (!said.empty() && frames < 10) {
    const LetteredPanel lettered = letterer.letterPanel(view, said);
    REQUIRE_FALSE(lettered.balloons.empty());
    for (const Balloon& balloon : lettered.balloons) {
      for (const std::string& word : wordsOf(balloon.text)) words.push_back(word);
      speakers.push_back(balloon.speaker);
      if (balloon.speaker == "green") continues.push_back(balloon.continues);
    }
    said = lettered.carriedOver;
    ++frames;
  }
  CHECK(frames >= 2);
  CHECK(said.empty());
  std::vector<std::string> expected = wordsOf(
      "Listen carefully. The exit is behind the blue door at the far end of the "
      "courtyard, past the two imps and the barrels. I will go left and draw their fire "
      "while you run for the door, and do not stop for anything at all. Got it.");
  CHECK(words == expected);
  CHECK(speakers.back() == "blue");
  REQUIRE(continues.size() >= 2);
  CHECK(std::all_of(continues.begin(), continues.end() - 1, [](bool c) { return c; }));
  CHECK(!continues.back());
}

TEST_CASE("a shout too big for its panel comes down toward the speech size before it is split") {
  LetteringOptions options = defaults();
  options.shoutScale = 3;  // letters too big for a line of four words to fit whole
  Letterer letterer(options);
  const PanelView view = twoSpeakers();
  const Utterance shout{BalloonKind::kShout, "green", "Contact! There's a spectre!"};
  const LetteredPanel lettered = letterer.letterPanel(view, {shout});
  CHECK(lettered.carriedOver.empty());  // said whole, in one picture
  REQUIRE(lettered.balloons.size() == 1);
  CHECK(lettered.balloons[0].text == shout.text);
  CHECK(lettered.balloons[0].fontSize < options.text.size * options.shoutScale);
  CHECK(lettered.balloons[0].fontSize >= options.text.size);
}

TEST_CASE("a sound effect is never carried into a second picture") {
  Letterer letterer(defaults());
  const PanelView view = twoSpeakers();
  // Words that fill the panel, then the shot's sound: it is drawn in this picture or not at all.
  const std::vector<Utterance> said = {
      {BalloonKind::kCaption, "",
       "Green opens fire on a zombieman across the whole courtyard, past the barrels."},
      {BalloonKind::kSpeech, "green",
       "Listen carefully. The exit is behind the blue door at the far end of the courtyard."},
      {BalloonKind::kSpeech, "blue", "Got it. I will go left and draw their fire."},
      {BalloonKind::kSound, "green", "BLAM!"}};
  std::vector<Utterance> rest = said;
  for (int frame = 0; frame < 10 && !rest.empty(); ++frame) {
    const LetteredPanel lettered = letterer.letterPanel(view, rest);
    for (const Utterance& carried : lettered.carriedOver)
      CHECK(carried.kind != BalloonKind::kSound);
    rest = lettered.carriedOver;
  }
  CHECK(rest.empty());
}

TEST_CASE("accented Latin, CJK and right-to-left text lay out with no missing glyph") {
  TextMeasurer measurer;
  const TextStyle style;
  for (const std::string text :
       {"Ça va? Où est la clé, señor Müller? Žluťoučký kůň.", "小心！后面有怪物。", "気をつけて！",
        "조심해!", "שלום, חבר", "مرحبا يا صديقي", "Привет!"}) {
    const TextBlock block = measurer.measure(text, style, 300);
    INFO(text);
    CHECK(block.unknownGlyphs == 0);
    CHECK(block.width > 0);
    CHECK(block.height > 0);
  }
}

TEST_CASE("CJK speech with no spaces is still split into pieces that fit") {
  Letterer letterer(defaults());
  std::string speech;
  for (int i = 0; i < 12; ++i) speech += "小心后面有怪物，我们必须马上离开这里。";
  const std::vector<std::string> pieces =
      letterer.splitSpeech({BalloonKind::kSpeech, "green", speech}, 640, 480);
  REQUIRE(pieces.size() >= 2);
  std::string rejoined;
  for (const std::string& piece : pieces) rejoined += piece;
  CHECK(rejoined == speech);
}

TEST_CASE("a missing font family is a warning that names it") {
  LetteringOptions options;
  options.text.families = "No Such Comic Font, DejaVu Sans";
  Letterer letterer(options);
  REQUIRE(letterer.warnings().size() == 1);
  CHECK_THAT(letterer.warnings()[0], Catch::Contains("No Such Comic Font"));
}

TEST_CASE("the default comic font is installed and gives no warning") {
  Letterer letterer(defaults());
  CHECK(letterer.warnings().empty());
}

TEST_CASE("a speaker's foreground, head and box come from the id buffer") {
  const FrameBuffers frame = testing::syntheticFrame(512, 384);
  const PanelForeground foreground = findPanelForeground(frame, {"green", "blue", "imp"});
  const cv::Mat mask = stylize::foregroundMask(frame);
  CHECK(cv::norm(mask, foreground.mask, cv::NORM_INF) == 0);
  REQUIRE(foreground.entities.size() == 3);
  for (const PanelEntity& entity : foreground.entities) {
    INFO(entity.id);
    CHECK(entity.box.width > 4);
    CHECK(entity.head.x > entity.box.x);
    CHECK(entity.head.x < entity.box.right());
    CHECK(entity.head.y >= entity.box.y);
    CHECK(entity.head.y < entity.box.y + entity.box.height * 0.2);
    CHECK(foreground.box.x <= entity.box.x);
    CHECK(foreground.box.right() >= entity.box.right());
  }
  CHECK(foreground.entities[0].id == "green");
}

TEST_CASE("an entity id beyond the session's entities is refused") {
  const FrameBuffers frame = testing::syntheticFrame(64, 48);
  CHECK_THROWS_AS(findPanelForeground(frame, {"green"}), std::invalid_argument);
}

TEST_CASE("the placement section of a style sheet sets the options") {
  TomlDocument doc = TomlDocument::parse("max-width = 0.4\nforeground-weight = 80\n", "s.toml");
  StrictTable table = doc.root();
  LetteringOptions options;
  readPlacementOptions(table, options);
  table.finish();
  CHECK(options.maxWidth == 0.4);
  CHECK(options.foregroundWeight == 80);
  CHECK(options.gap == LetteringOptions{}.gap);
}

TEST_CASE("a panel too small for any balloon still takes its first words") {
  Letterer letterer(defaults());
  PanelView view;
  view.width = 96;
  view.height = 64;
  const LetteredPanel lettered =
      letterer.letterPanel(view, {{BalloonKind::kSpeech, "green", "Extraordinarily long words"}});
  REQUIRE(lettered.balloons.size() == 1);
  CHECK(inside(lettered.balloons[0].box, view.width, view.height));
  CHECK(lettered.balloons[0].text.size() < std::string("Extraordinarily long words").size());
}

TEST_CASE("a sound effect too wide for a small panel gets smaller letters and is never split") {
  using namespace gamecomic;
  lettering::Letterer letterer(lettering::LetteringOptions{});
  lettering::PanelView view;
  view.width = 300;
  view.height = 240;
  const auto lettered = letterer.letterPanel(view, {{BalloonKind::kSound, "", "KA-BOOOOOOM!"}});
  REQUIRE(lettered.balloons.size() == 1);
  CHECK(lettered.balloons[0].text == "KA-BOOOOOOM!");
  CHECK(lettered.carriedOver.empty());
  CHECK(lettered.balloons[0].box.right() <= view.width);
}
