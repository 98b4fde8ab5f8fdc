// Balloon sizing, splitting of long speech and placement on a panel.
#include "lettering/letterer.h"

#include <glib.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <optional>

namespace gamecomic::lettering {

void readPlacementOptions(StrictTable& table, LetteringOptions& o) {
  o.maxWidth = table.number("max-width", o.maxWidth, {0.1, 1});
  o.maxHeight = table.number("max-height", o.maxHeight, {0.1, 1});
  o.margin = table.number("margin", o.margin, {0, 0.2});
  o.gap = table.number("gap", o.gap, {0, 0.2});
  o.shape = table.number("shape", o.shape, {0.5, 4});
  o.foregroundWeight = table.number("foreground-weight", o.foregroundWeight, {0, 1000});
  o.distanceWeight = table.number("distance-weight", o.distanceWeight, {0, 1000});
  o.sideWeight = table.number("side-weight", o.sideWeight, {0, 1000});
  o.belowWeight = table.number("below-weight", o.belowWeight, {0, 1000});
  o.orderWeight = table.number("order-weight", o.orderWeight, {0, 1000});
  o.maxCover = table.number("max-cover", o.maxCover, {0, 1});
}

Letterer::Letterer(LetteringOptions options) : options_(std::move(options)) {
  const std::string substitute = measurer_.substituteFor(options_.text);
  if (!substitute.empty()) {
    std::string wanted = options_.text.families.substr(0, options_.text.families.find(','));
    warnings_.push_back("font family '" + wanted + "' is not installed; balloons use '" +
                        substitute + "' instead");
  }
}

// A whisper keeps the lettering's size: its dashed balloon says it is one.
TextStyle Letterer::styleFor(BalloonKind kind) const {
  TextStyle style = options_.text;
  switch (kind) {
    case BalloonKind::kShout:
      style.size *= options_.shoutScale;
      break;
    case BalloonKind::kSound:
      style.size *= options_.soundScale;
      style.bold = true;
      break;
    default:
      break;
  }
  return style;
}

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

bool isEllipse(BalloonKind kind) {
  return kind != BalloonKind::kCaption && kind != BalloonKind::kSound;
}

using Token = SpeechToken;

// The words of a text, each knowing whether a space came before it.
std::vector<Token> words(const std::string& text) {
  std::vector<Token> tokens;
  size_t i = 0;
  bool space = false;
  while (i < text.size()) {
    if (text[i] == ' ' || text[i] == '\t' || text[i] == '\n') {
      space = !tokens.empty();
      ++i;
      continue;
    }
    size_t end = text.find_first_of(" \t\n", i);
    if (end == std::string::npos) end = text.size();
    tokens.push_back(Token{text.substr(i, end - i), space});
    space = false;
    i = end;
  }
  return tokens;
}

// A balloon sized, with the widest its box may be for its text.
struct Sized {
  Balloon balloon;
  double maxWidth = 0;
};

// Sizes within limits; the best-shaped candidate that fits, else the best-shaped of all. A word
// wider than a balloon may be widens it, up to wordBoxWidth, before its letters get smaller: the
// lettering keeps one size through the book where it can. The width limit that applies to the
// text comes back with the balloon.
Sized sizeWithin(const TextMeasurer& measurer, const TextStyle& baseStyle, const Utterance& u,
                 const LetteringOptions& options, double maxBoxWidth, double maxBoxHeight,
                 double wordBoxWidth = 0) {
  TextStyle style = baseStyle;
  Sized sized;
  sized.maxWidth = maxBoxWidth;
  Balloon& balloon = sized.balloon;
  balloon.kind = u.kind;
  balloon.speaker = u.speaker;
  balloon.text = u.text;
  balloon.fontSize = style.size;
  TextBlock oneLine = measurer.measure(u.text, style, -1);

  if (u.kind == BalloonKind::kSound) {
    // Big letters on one line; a little room for the tilt and the outline.
    balloon.box = Rect{0, 0, oneLine.width * 1.12 + style.size * 0.2,
                       oneLine.height * 1.1 + oneLine.width * 0.12};
    // A sound effect is one word-picture: too big, it gets smaller letters, never split.
    const double scale =
        std::min({1.0, maxBoxWidth / balloon.box.width, maxBoxHeight / balloon.box.height});
    balloon.box.width *= scale;
    balloon.box.height *= scale;
    balloon.fontSize = style.size * scale;
    return sized;
  }

  const double inner = u.kind == BalloonKind::kCaption ? 1.0
                       : u.kind == BalloonKind::kShout ? options.shoutInner
                                                       : options.speechInner;
  // Wrap widths from one line down to a few words' width, never narrower than the longest
  // word: a word is broken only when it is wider than the balloon may be, and before that it
  // gets letters down to half the size.
  const auto longestWordAt = [&](const TextStyle& at) {
    double longest = 0;
    for (const Token& word : words(u.text))
      longest = std::max(longest, measurer.measure(word.text, at, -1).width);
    return longest;
  };
  const auto padding = [&] {
    return u.kind == BalloonKind::kCaption ? options.captionPadding * style.size : 0;
  };
  const auto roomIn = [&](double boxWidth) { return boxWidth * inner - 2 * padding(); };
  const auto shrinkTo = [&](double size) {
    style.size = size;
    balloon.fontSize = size;
    oneLine = measurer.measure(u.text, style, -1);
  };
  double longestWord = longestWordAt(style);
  if (longestWord + 1 > roomIn(maxBoxWidth) && maxBoxWidth > 0) {
    // A shout's letters come down to the speech size first, then the balloon widens.
    if (style.size > options.text.size) {
      shrinkTo(std::max(options.text.size, style.size * roomIn(maxBoxWidth) / (longestWord + 1)));
      longestWord = longestWordAt(style);
    }
    const double needed = (longestWord + 1) / inner + 2 * padding();
    sized.maxWidth = std::max(maxBoxWidth, std::min(needed + 1, wordBoxWidth));
  }
  const double room = roomIn(sized.maxWidth);
  if (longestWord + 1 > room && room > 0) {
    // text does not scale quite linearly
    shrinkTo(style.size * std::max(0.5, 0.97 * room / (longestWord + 1)));
    longestWord = longestWordAt(style);
  }
  const double pad = padding();
  std::optional<Rect> bestFitting, bestAny;
  double bestFittingCost = kInfinity, bestAnyCost = kInfinity;
  const double narrowest = std::min(oneLine.width, std::max(style.size * 4, longestWord + 1.0));
  constexpr int kSteps = 14;
  for (int step = 0; step <= kSteps; ++step) {
    const double wrap = oneLine.width * std::pow(narrowest / oneLine.width, step / double(kSteps));
    const TextBlock block = step == 0 ? oneLine : measurer.measure(u.text, style, wrap + 0.5);
    // The publisher wraps at the box's inner width: the widest line plus a hair keeps the
    // same line breaks.
    const double textWidth = block.width + 1.0;
    Rect box{0, 0, textWidth / inner + 2 * pad, block.height / inner + 2 * pad};
    if (u.kind == BalloonKind::kThought) {
      // The cloud's bumps take room at the rim.
      box.width += style.size * 0.4;
      box.height += style.size * 0.4;
    }
    double cost = std::fabs(std::log(box.width / box.height / options.shape));
    if (isEllipse(u.kind) && !block.lineWidths.empty()) {
      // A roughly diamond block of text: each line should fill the same share of the
      // ellipse's width at its height, and none should stick out of it.
      const double lineHeight = block.height / block.lineWidths.size();
      double sum = 0, sumSquares = 0;
      for (size_t i = 0; i < block.lineWidths.size(); ++i) {
        const double y = (i + 0.5) * lineHeight - block.height / 2;
        const double relative = std::min(0.99, std::fabs(2 * y / box.height));
        const double ellipseWidth = box.width * std::sqrt(1 - relative * relative);
        const double share = block.lineWidths[i] / ellipseWidth;
        sum += share;
        sumSquares += share * share;
        cost += 4 * std::max(0.0, share - 0.92);
      }
      const double n = static_cast<double>(block.lineWidths.size());
      cost += 2 * std::max(0.0, sumSquares / n - (sum / n) * (sum / n));
    }
    if (cost < bestAnyCost) {
      bestAnyCost = cost;
      bestAny = box;
    }
    if (box.width <= sized.maxWidth && box.height <= maxBoxHeight && cost < bestFittingCost) {
      bestFittingCost = cost;
      bestFitting = box;
    }
    if (oneLine.width <= narrowest) break;
  }
  balloon.box = bestFitting ? *bestFitting : *bestAny;
  return sized;
}

std::vector<Token> characters(const Token& word) {
  std::vector<Token> out;
  const char* p = word.text.c_str();
  const char* end = p + word.text.size();
  bool first = true;
  while (p < end) {
    const char* next = g_utf8_find_next_char(p, end);
    if (next == nullptr) next = end;
    out.push_back(Token{std::string(p, next), first && word.spaceBefore});
    first = false;
    p = next;
  }
  return out;
}

std::string joined(const std::vector<Token>& tokens, size_t begin, size_t end) {
  std::string text;
  for (size_t i = begin; i < end; ++i) {
    if (i > begin && tokens[i].spaceBefore) text += ' ';
    text += tokens[i].text;
  }
  return text;
}

bool endsSentence(const std::string& word) {
  if (word.empty()) return false;
  const char last = word.back();
  return last == '.' || last == '!' || last == '?' || word.ends_with("。") ||
         word.ends_with("！") || word.ends_with("？");
}

// --- placement geometry ---

struct Segment {
  Point a, b;
};

double cross(Point o, Point a, Point b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

bool segmentsCross(const Segment& s, const Segment& t) {
  const double d1 = cross(t.a, t.b, s.a), d2 = cross(t.a, t.b, s.b);
  const double d3 = cross(s.a, s.b, t.a), d4 = cross(s.a, s.b, t.b);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 &&
         d4 != 0;
}

bool segmentHitsRect(const Segment& s, const Rect& r) {
  auto inside = [&](Point p) {
    return p.x > r.x && p.x < r.right() && p.y > r.y && p.y < r.bottom();
  };
  if (inside(s.a) || inside(s.b)) return true;
  const Point corners[4] = {
      {r.x, r.y}, {r.right(), r.y}, {r.right(), r.bottom()}, {r.x, r.bottom()}};
  for (int i = 0; i < 4; ++i) {
    if (segmentsCross(s, Segment{corners[i], corners[(i + 1) % 4]})) return true;
  }
  return false;
}

bool rectsOverlap(const Rect& a, const Rect& b, double gap) {
  return a.x < b.right() + gap && b.x < a.right() + gap && a.y < b.bottom() + gap &&
         b.y < a.bottom() + gap;
}

// The point of the box's ellipse in the direction of target.
Point ellipseRim(const Rect& box, Point target) {
  const double cx = box.x + box.width / 2, cy = box.y + box.height / 2;
  const double dx = target.x - cx, dy = target.y - cy;
  const double rx = box.width / 2, ry = box.height / 2;
  const double scale = std::sqrt((dx / rx) * (dx / rx) + (dy / ry) * (dy / ry));
  if (scale <= 1e-9) return Point{cx, cy};
  return Point{cx + dx / scale, cy + dy / scale};
}

// Share of an ellipse or rectangle covered by the foreground, from row prefix sums of a
// coarse coverage grid.
class Coverage {
 public:
  Coverage(const cv::Mat& foreground, int width, int height) {
    cell_ = std::max(1, width / 256);
    cols_ = (width + cell_ - 1) / cell_;
    rows_ = (height + cell_ - 1) / cell_;
    prefix_.assign(static_cast<size_t>(rows_) * (cols_ + 1), 0.0);
    if (foreground.empty()) return;
    cv::Mat binary, coarse;
    cv::threshold(foreground, binary, 0, 1.0, cv::THRESH_BINARY);
    binary.convertTo(binary, CV_32F);
    cv::resize(binary, coarse, cv::Size(cols_, rows_), 0, 0, cv::INTER_AREA);
    for (int r = 0; r < rows_; ++r) {
      const float* row = coarse.ptr<float>(r);
      double* out = &prefix_[static_cast<size_t>(r) * (cols_ + 1)];
      for (int c = 0; c < cols_; ++c) out[c + 1] = out[c] + row[c];
    }
  }

  double share(const Rect& box, bool ellipse) const {
    const double cx = box.x + box.width / 2, cy = box.y + box.height / 2;
    const double rx = box.width / 2, ry = box.height / 2;
    double covered = 0, area = 0;
    const int r0 = std::max(0, static_cast<int>(box.y / cell_));
    const int r1 = std::min(rows_ - 1, static_cast<int>(box.bottom() / cell_));
    for (int r = r0; r <= r1; ++r) {
      const double y = (r + 0.5) * cell_;
      double halfWidth = rx;
      if (ellipse) {
        const double dy = (y - cy) / ry;
        if (std::fabs(dy) >= 1) continue;
        halfWidth = rx * std::sqrt(1 - dy * dy);
      }
      const int c0 = std::clamp(static_cast<int>(std::lround((cx - halfWidth) / cell_)), 0, cols_);
      const int c1 = std::clamp(static_cast<int>(std::lround((cx + halfWidth) / cell_)), 0, cols_);
      if (c1 <= c0) continue;
      const double* row = &prefix_[static_cast<size_t>(r) * (cols_ + 1)];
      covered += row[c1] - row[c0];
      area += c1 - c0;
    }
    return area > 0 ? covered / area : 0;
  }

 private:
  int cell_ = 1, cols_ = 0, rows_ = 0;
  std::vector<double> prefix_;
};

const PanelEntity* findEntity(const PanelView& view, const std::string& id) {
  if (id.empty()) return nullptr;
  for (const PanelEntity& entity : view.entities) {
    if (entity.id == id) return &entity;
  }
  return nullptr;
}

// Where a tail ends: at the mouth, a little below the head point.
Point mouthOf(const PanelEntity& entity) {
  return Point{entity.head.x,
               std::min(entity.box.bottom(), entity.head.y + 0.07 * entity.box.height)};
}

// A caption box may run across the picture, as a narrator's strip along its top does.
constexpr double kCaptionMaxWidth = 0.9;

// Within the panel's limits; a long word may widen the balloon to the panel's width inside
// the margins.
Sized sizeInPanel(const TextMeasurer& measurer, const TextStyle& style, const Utterance& u,
                  const LetteringOptions& options, int width, int height) {
  const double inside = width * (1 - 2 * options.margin);
  const double share = u.kind == BalloonKind::kCaption
                           ? std::max(options.maxWidth, kCaptionMaxWidth)
                           : options.maxWidth;
  return sizeWithin(measurer, style, u, options, std::min(share * width, inside),
                    std::min(options.maxHeight * height, height - 2 * options.margin * width),
                    inside);
}

bool fits(const Sized& sized, const LetteringOptions& options, int width, int height) {
  const double margin = options.margin * width;
  return sized.balloon.box.width <= std::min(sized.maxWidth, width - 2 * margin) + 1e-9 &&
         sized.balloon.box.height <=
             std::min(options.maxHeight * height, height - 2 * margin) + 1e-9;
}

}  // namespace

Balloon Letterer::sizeBalloon(const Utterance& utterance) const {
  return sizeWithin(measurer_, styleFor(utterance.kind), utterance, options_, kInfinity, kInfinity)
      .balloon;
}

std::vector<std::string> Letterer::splitSpeech(const Utterance& utterance, int width,
                                               int height) const {
  std::vector<std::string> pieces;
  for (const auto& [begin, end] : splitPieces(utterance, width, height)) {
    pieces.push_back(joined(tokens_, begin, end));
  }
  return pieces;
}

TextStyle Letterer::styleIn(const Utterance& utterance, int width, int height) const {
  TextStyle style = styleFor(utterance.kind);
  if (utterance.kind != BalloonKind::kShout) return style;
  const double shout = style.size, speech = options_.text.size;
  for (int step = 0; step <= 4; ++step) {
    style.size = shout + (speech - shout) * step / 4.0;
    if (fits(sizeInPanel(measurer_, style, utterance, options_, width, height), options_, width,
             height))
      return style;
  }
  style.size = shout;
  return style;
}

std::vector<std::pair<size_t, size_t>> Letterer::splitPieces(const Utterance& utterance, int width,
                                                             int height) const {
  const TextStyle style = styleIn(utterance, width, height);
  auto fitsText = [&](const std::string& text) {
    Utterance piece = utterance;
    piece.text = text;
    return fits(sizeInPanel(measurer_, style, piece, options_, width, height), options_, width,
                height);
  };

  tokens_.clear();
  const std::vector<Token> all = words(utterance.text);
  const bool whole = fitsText(utterance.text);
  for (const Token& word : all) {
    if (whole || fitsText(word.text)) {
      tokens_.push_back(word);
    } else {
      for (const Token& c : characters(word)) tokens_.push_back(c);
    }
  }
  std::vector<std::pair<size_t, size_t>> pieces;
  if (whole) {
    pieces.emplace_back(0, tokens_.size());
    return pieces;
  }
  size_t begin = 0;
  while (begin < tokens_.size()) {
    // The longest run of tokens that fits, found by growing (texts are short).
    size_t end = begin + 1;
    while (end < tokens_.size() && fitsText(joined(tokens_, begin, end + 1))) ++end;
    if (end < tokens_.size()) {
      // Prefer to end the piece with a sentence, if that keeps at least half of it.
      for (size_t cut = end; cut > begin + (end - begin + 1) / 2; --cut) {
        if (endsSentence(tokens_[cut - 1].text)) {
          end = cut;
          break;
        }
      }
    }
    pieces.emplace_back(begin, end);
    begin = end;
  }
  return pieces;
}

LetteredPanel Letterer::letterPanel(const PanelView& view,
                                    const std::vector<Utterance>& utterances) {
  LetteredPanel result;
  const int width = view.width;
  const int height = view.height;
  if (width <= 0 || height <= 0) {
    result.carriedOver = utterances;
    return result;
  }
  const Coverage coverage(view.foreground, width, height);
  const double margin = options_.margin * width;
  const double gap = options_.gap * width;
  const double diagonal = std::hypot(width, height);
  const double step = std::max(4.0, width / 96.0);
  const bool leftToRight = options_.direction == ReadingDirection::kLeftToRight;
  std::vector<Segment> tails;

  // What is left to letter here. Words that find no room go on in the next, equivalent frame;
  // the sound effects among them stay, to be drawn in this picture (the moment they belong to)
  // or not at all.
  std::vector<Utterance> queue = utterances;
  const auto carryFrom = [&](size_t from) {
    std::vector<Utterance> stay;
    for (size_t k = from; k < queue.size(); ++k)
      (queue[k].kind == BalloonKind::kSound ? stay : result.carriedOver).push_back(queue[k]);
    queue.resize(from);
    queue.insert(queue.end(), stay.begin(), stay.end());
    return !stay.empty();
  };
  for (size_t index = 0; index < queue.size(); ++index) {
    const Utterance utterance = queue[index];
    // Nothing to letter: an empty balloon would only be clutter.
    if (utterance.text.find_first_not_of(" \t\n") == std::string::npos) continue;
    const std::vector<std::pair<size_t, size_t>> pieces = splitPieces(utterance, width, height);
    Utterance first = utterance;
    first.text = pieces.empty() ? "" : joined(tokens_, pieces.front().first, pieces.front().second);
    const std::string rest =
        pieces.size() > 1 ? joined(tokens_, pieces[1].first, tokens_.size()) : "";
    const TextStyle style = styleIn(utterance, width, height);
    Sized sized = sizeInPanel(measurer_, style, first, options_, width, height);
    Balloon& balloon = sized.balloon;
    const bool sound = utterance.kind == BalloonKind::kSound;
    if (!fits(sized, options_, width, height)) {
      if (sound && !result.balloons.empty()) continue;  // no room for it in this picture
      if (!result.balloons.empty()) {
        if (!carryFrom(index)) return result;
        --index;  // the sound effects that stay, from here
        continue;
      }
      // Even one word is too big for this (tiny) panel. The first balloon of a panel is always
      // placed, so that lettering frame after frame ends: smaller letters, and at worst a box
      // clamped to the image (the publisher shrinks the text into it).
      TextStyle smaller = style;
      for (int step = 0; step < 6 && !fits(sized, options_, width, height); ++step) {
        smaller.size *= 0.85;
        sized = sizeInPanel(measurer_, smaller, first, options_, width, height);
      }
      balloon.box.width = std::min(balloon.box.width, width - 2 * options_.margin * width);
      balloon.box.height = std::min(balloon.box.height, height - 2 * options_.margin * width);
      if (balloon.box.width <= 0 || balloon.box.height <= 0) {
        if (sound) continue;  // no room for it in this picture
        if (!carryFrom(index)) return result;
        --index;  // the sound effects that stay, from here
        continue;
      }
    }

    const PanelEntity* speaker = findEntity(view, utterance.speaker);
    const bool tailed = speaker != nullptr && isEllipse(utterance.kind);
    int preferredSide = 0;
    if (tailed) {
      auto [it, inserted] = sides_.try_emplace(utterance.speaker, 0);
      if (inserted) {
        const int alternate = (sides_.size() % 2 == 1) ? -1 : 1;
        it->second = leftToRight ? alternate : -alternate;
      }
      preferredSide = it->second;
    }
    const Point mouth = tailed ? mouthOf(*speaker) : Point{};
    Point anchor{width / 2.0, height * 0.15};
    if (speaker != nullptr) {
      anchor = utterance.kind == BalloonKind::kSound
                   ? Point{speaker->box.x + speaker->box.width / 2,
                           speaker->box.y + speaker->box.height / 2}
                   : speaker->head;
    } else if (utterance.kind == BalloonKind::kCaption) {
      const bool right = leftToRight == utterance.closing;
      anchor = Point{right ? static_cast<double>(width) : 0.0,
                     utterance.closing ? static_cast<double>(height) : 0.0};
    }

    const double w = balloon.box.width, h = balloon.box.height;
    double bestCost = kInfinity;
    Rect bestBox;
    std::optional<Segment> bestTail;
    double bestCovered = 0;
    bool bestOutOfOrder = false;
    for (double y = margin; y + h <= height - margin + 1e-9; y += step) {
      for (double x = margin; x + w <= width - margin + 1e-9; x += step) {
        const Rect box{x, y, w, h};
        bool blocked = false;
        for (const Balloon& other : result.balloons) {
          if (rectsOverlap(box, other.box, gap)) {
            blocked = true;
            break;
          }
        }
        if (blocked) continue;
        const Point centre{x + w / 2, y + h / 2};
        const double covered = coverage.share(box, utterance.kind != BalloonKind::kCaption);
        double cost = options_.foregroundWeight * covered *
                      (utterance.kind == BalloonKind::kSound ? 0.5 : 1.0);
        std::optional<Segment> tail;
        if (tailed) {
          const Point base = ellipseRim(box, mouth);
          tail = Segment{base, mouth};
          const double length = std::hypot(mouth.x - base.x, mouth.y - base.y);
          const double size = balloon.fontSize;
          cost +=
              options_.distanceWeight * (length + 3 * std::max(0.0, length - 3 * size)) / diagonal;
          if (length < 0.6 * size) cost += options_.distanceWeight * 0.02;
          const int side = centre.x < speaker->head.x ? -1 : 1;
          if (side != preferredSide) cost += options_.sideWeight;
          if (centre.y > speaker->head.y) {
            cost += options_.belowWeight * (centre.y - speaker->head.y) / height;
          }
          // Tails never cross each other nor pass through another balloon.
          bool crossing = false;
          for (const Segment& other : tails) crossing = crossing || segmentsCross(*tail, other);
          for (const Balloon& other : result.balloons) {
            crossing = crossing || segmentHitsRect(*tail, other.box);
          }
          if (crossing) continue;
        } else {
          cost += options_.distanceWeight * std::hypot(centre.x - anchor.x, centre.y - anchor.y) /
                  diagonal;
        }
        bool coversTail = false;
        for (const Segment& other : tails) coversTail = coversTail || segmentHitsRect(other, box);
        if (coversTail) continue;
        bool outOfOrder = false;
        if (!result.balloons.empty()) {
          // Speech order is reading order: left to right (or right to left), top to bottom.
          const Rect& previous = result.balloons.back().box;
          const double tolerance = 0.25 * std::min(h, previous.height);
          bool after;
          if (box.y >= previous.bottom() - tolerance) {
            after = true;
          } else if (box.bottom() <= previous.y + tolerance) {
            after = false;
          } else {
            const double previousCentre = previous.x + previous.width / 2;
            after = leftToRight ? centre.x > previousCentre : centre.x < previousCentre;
          }
          if (!after) cost += options_.orderWeight;
          outOfOrder = !after;
        }
        if (cost < bestCost) {
          bestCost = cost;
          bestBox = box;
          bestTail = tail;
          bestCovered = covered;
          bestOutOfOrder = outOfOrder;
        }
      }
    }
    // A sound effect is part of the drawing of its moment: drawn over the action when it must
    // be, left out where there is no room at all, never carried into a second picture.
    if (sound && bestCost == kInfinity) continue;
    const bool crowded =
        !sound && !result.balloons.empty() && (bestOutOfOrder || bestCovered > options_.maxCover);
    if (bestCost == kInfinity || crowded) {
      // No room left beside the balloons already placed, or only over the entities or out of
      // reading order: the rest goes on in the next, equivalent frame.
      if (!carryFrom(index)) return result;
      --index;
      continue;
    }
    balloon.box = bestBox;
    if (bestTail) {
      balloon.tail = bestTail->b;
      tails.push_back(*bestTail);
    }
    if (utterance.kind == BalloonKind::kSound || utterance.kind == BalloonKind::kCaption) {
      balloon.speaker.clear();
    }
    balloon.continues = !rest.empty();
    result.balloons.push_back(balloon);
    if (!rest.empty()) {
      Utterance carried = utterance;
      carried.text = rest;
      result.carriedOver.push_back(carried);
      if (!carryFrom(index + 1)) return result;
    }
  }
  return result;
}

}  // namespace gamecomic::lettering
