#include "scener/plot.h"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/math.h"
#include "core/svg_ids.h"
#include "core/text.h"

namespace gamecomic::scener {
namespace {

constexpr double kWidth = 1200, kHeight = 960;
constexpr double kLeft = 80, kRight = 110, kTop = 56, kPanelHeight = 230, kGap = 68;

struct Color {
  double r, g, b;
};
constexpr Color kInk{0.1, 0.1, 0.1}, kGrid{0.88, 0.88, 0.88}, kLevelLine{0.12, 0.32, 0.7},
    kSignal{0.1, 0.5, 0.25}, kSmooth{0.55, 0.2, 0.6}, kCut{0.35, 0.35, 0.35},
    kGranularity{0.85, 0.25, 0.15};
// Interesting events, from level 1 (strongest) to level 4.
constexpr Color kEventColors[4] = {
    {0.95, 0.55, 0.1}, {0.98, 0.7, 0.35}, {0.99, 0.82, 0.6}, {1.0, 0.92, 0.8}};

void setColor(cairo_t* cr, Color c, double alpha = 1) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

// A step of 1, 2 or 5 times a power of ten giving about `count` divisions of span.
double niceStep(double span, int count) {
  if (!(span > 0)) return 1;
  const double raw = span / count;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double factor : {1.0, 2.0, 5.0, 10.0}) {
    if (raw <= factor * power) return factor * power;
  }
  return 10 * power;
}

std::string label(double value, double step) {
  char text[32];
  const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step)));
  std::snprintf(text, sizeof text, "%.*f", decimals, std::abs(value) < step * 1e-6 ? 0.0 : value);
  return text;
}

void showText(cairo_t* cr, double x, double y, const std::string& text, double alignX = 0,
              double alignY = 0) {
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  cairo_move_to(cr, x - alignX * extents.width - extents.x_bearing,
                y - alignY * extents.height - extents.y_bearing);
  cairo_show_text(cr, text.c_str());
}

// One panel: its place on the page and the value range it shows.
class Panel {
 public:
  Panel(cairo_t* cr, const ScenedStory& story, double top, double low, double high)
      : cr_(cr), story_(story), top_(top), low_(low), high_(high) {
    if (!(high_ > low_)) high_ = low_ + 1;
    const double pad = (high_ - low_) * 0.06;
    high_ += pad;
    if (low_ < 0) low_ -= pad;
  }
  double x(double tick) const {
    return kLeft + (kWidth - kLeft - kRight) * tick / std::max(1, story_.lastTick);
  }
  double y(double value) const { return top_ + kPanelHeight * (high_ - value) / (high_ - low_); }
  double left() const { return kLeft; }
  double right() const { return kWidth - kRight; }
  double top() const { return top_; }
  double bottom() const { return top_ + kPanelHeight; }

  void shade(int start, int end, Color color, double alpha = 1) const {
    setColor(cr_, color, alpha);
    cairo_rectangle(cr_, x(start), top(), std::max(1.0, x(end + 1) - x(start)), kPanelHeight);
    cairo_fill(cr_);
  }

  void axes(const std::string& title, const std::string& unit) const {
    cairo_set_font_size(cr_, 13);
    const double seconds = static_cast<double>(story_.lastTick) / story_.tickrate;
    const double timeStep = niceStep(seconds, 12);
    cairo_set_line_width(cr_, 1);
    for (double s = 0; s <= seconds + 1e-9; s += timeStep) {
      const double px = x(s * story_.tickrate);
      setColor(cr_, kGrid);
      cairo_move_to(cr_, px, top());
      cairo_line_to(cr_, px, bottom());
      cairo_stroke(cr_);
      setColor(cr_, kInk);
      cairo_move_to(cr_, px, bottom());
      cairo_line_to(cr_, px, bottom() + 5);
      cairo_stroke(cr_);
      showText(cr_, px, bottom() + 8, label(s, timeStep), 0.5, 0);
    }
    const double valueStep = niceStep(high_ - low_, 5);
    for (double v = std::ceil(low_ / valueStep) * valueStep; v <= high_ + 1e-9; v += valueStep) {
      setColor(cr_, kGrid);
      cairo_move_to(cr_, left(), y(v));
      cairo_line_to(cr_, right(), y(v));
      cairo_stroke(cr_);
      setColor(cr_, kInk);
      cairo_move_to(cr_, left() - 5, y(v));
      cairo_line_to(cr_, left(), y(v));
      cairo_stroke(cr_);
      showText(cr_, left() - 8, y(v), label(v, valueStep), 1, 0.5);
    }
    if (low_ < 0 && high_ > 0) {
      setColor(cr_, kInk, 0.5);
      cairo_move_to(cr_, left(), y(0));
      cairo_line_to(cr_, right(), y(0));
      cairo_stroke(cr_);
    }
    setColor(cr_, kInk);
    cairo_rectangle(cr_, left(), top(), right() - left(), kPanelHeight);
    cairo_stroke(cr_);
    cairo_set_font_size(cr_, 15);
    showText(cr_, left(), top() - 8, title, 0, 1);
    cairo_set_font_size(cr_, 13);
    showText(cr_, right(), bottom() + 26, "time (s)", 1, 0);
    cairo_save(cr_);
    cairo_translate(cr_, 18, (top() + bottom()) / 2);
    cairo_rotate(cr_, -kPi / 2);
    showText(cr_, 0, 0, unit, 0.5, 0.5);
    cairo_restore(cr_);
  }

  void curve(const std::vector<double>& values, Color color, double width = 1.4) const {
    if (values.empty()) return;
    cairo_save(cr_);
    cairo_rectangle(cr_, left(), top(), right() - left(), kPanelHeight);
    cairo_clip(cr_);
    setColor(cr_, color);
    cairo_set_line_width(cr_, width);
    cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
    cairo_move_to(cr_, x(0), y(values[0]));
    for (size_t t = 1; t < values.size(); ++t)
      cairo_line_to(cr_, x(static_cast<double>(t)), y(values[t]));
    cairo_stroke(cr_);
    cairo_restore(cr_);
  }

  // labelY: where the name goes, which may be moved off the line so names do not overlap.
  void level(double value, Color color, const std::string& name, bool dashed,
             double labelY = -1) const {
    setColor(cr_, color);
    cairo_set_line_width(cr_, 1.2);
    const double dash[] = {6, 4};
    cairo_set_dash(cr_, dash, dashed ? 2 : 0, 0);
    cairo_move_to(cr_, left(), y(value));
    cairo_line_to(cr_, right(), y(value));
    cairo_stroke(cr_);
    cairo_set_dash(cr_, nullptr, 0, 0);
    cairo_set_font_size(cr_, 12);
    showText(cr_, right() + 6, labelY < 0 ? y(value) : labelY, name, 0, 0.5);
  }

  void cut(int tick) const {
    setColor(cr_, kCut);
    cairo_set_line_width(cr_, 1.5);
    cairo_move_to(cr_, x(tick), top());
    cairo_line_to(cr_, x(tick), bottom());
    cairo_stroke(cr_);
  }

 private:
  cairo_t* cr_;
  const ScenedStory& story_;
  double top_, low_, high_;
};

std::pair<double, double> rangeOf(const std::vector<double>& values) {
  if (values.empty()) return {0, 1};
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  return {std::min(0.0, *low), std::max(0.0, *high)};
}

void draw(cairo_t* cr, const ScenedStory& story) {
  setColor(cr, {1, 1, 1});
  cairo_paint(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  setColor(cr, kInk);
  cairo_set_font_size(cr, 18);
  showText(cr, kLeft, 14, "The story of " + story.pov + " in " + story.logPath, 0, 0);

  // The full segmentation, to shade the scenes that are kept.
  std::vector<std::pair<int, int>> segments;
  for (size_t i = 0; i <= story.cuts.size(); ++i) {
    segments.push_back({i == 0 ? 0 : story.cuts[i - 1],
                        i == story.cuts.size() ? story.lastTick : story.cuts[i] - 1});
  }

  // (a) l
  auto [lowL, highL] = rangeOf(story.interactionLevel);
  Panel a(cr, story, kTop + 24, lowL, highL);
  a.axes("(a) interaction level l(t)", "l");
  a.curve(story.interactionLevel, kLevelLine, 1);

  // (b) h, granularity, cuts and scene numbers
  auto [lowH, highH] = rangeOf(story.sceneSignal);
  lowH = std::min(lowH, story.granularity);
  highH = std::max(highH, story.granularity);
  const double topB = a.bottom() + kGap;
  Panel b(cr, story, topB, lowH, highH);
  for (const Scene& scene : story.scenes) b.shade(scene.start, scene.end, {0.85, 0.93, 0.86});
  b.axes("(b) h(t) = G * (l - s): scenes where h is above the granularity (kept ones shaded)", "h");
  for (const int cut : story.cuts) b.cut(cut);
  b.level(story.granularity, kGranularity, "granularity", true);
  b.curve(story.sceneSignal, kSignal, 1.6);
  cairo_set_font_size(cr, 12);
  setColor(cr, kInk);
  for (size_t i = 0; i < segments.size(); ++i) {
    if (story.sceneSignal[static_cast<size_t>(segments[i].first)] < story.granularity) continue;
    const double middle = (b.x(segments[i].first) + b.x(segments[i].second + 1)) / 2;
    if (b.x(segments[i].second + 1) - b.x(segments[i].first) > 14) {
      showText(cr, middle, b.top() + 4, std::to_string(i + 1), 0.5, 0);
    }
  }

  // (c) smoothed l, the level thresholds and the interesting events
  auto [lowS, highS] = rangeOf(story.smoothedLevel);
  const double topC = b.bottom() + kGap;
  Panel c(cr, story, topC, lowS, std::max(highS, story.thresholds[0]));
  for (const Scene& scene : story.scenes) {
    for (const InterestingEvent& event : scene.events)
      c.shade(event.start, event.end, kEventColors[event.level - 1]);
  }
  c.axes("(c) smoothed l(t): interesting events above the level-of-detail thresholds",
         "smoothed l");
  for (const int cut : story.cuts) c.cut(cut);
  const char* names[4] = {"lod 1", "lod 2", "lod 3", "lod 4"};
  // Level 1 is the highest line; each next name goes at least one text line below the last.
  double labelY = -1e9;
  for (int level = 0; level < kLevelsOfDetail; ++level) {
    labelY = std::max(c.y(story.thresholds[level]), labelY + 14);
    c.level(story.thresholds[level], {0.7 - 0.15 * level, 0.2, 0.1 + 0.15 * level}, names[level],
            level > 0, labelY);
  }
  c.curve(story.smoothedLevel, kSmooth, 1.6);
  for (const Scene& scene : story.scenes) {
    for (const InterestingEvent& event : scene.events) {
      setColor(cr, kInk);
      cairo_arc(cr, c.x(event.peak), c.y(event.peakLevel), 3, 0, 2 * kPi);
      cairo_fill(cr);
    }
  }
}

cairo_status_t appendBytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

void plotStory(const ScenedStory& story, const std::filesystem::path& path) {
  const std::string extension = path.extension().string();
  if (extension != ".svg" && extension != ".png") {
    throw UsageError("the plot " + path.string() + " must end in .svg or .png");
  }
  std::string bytes;
  cairo_surface_t* surface =
      extension == ".svg"
          ? cairo_svg_surface_create_for_stream(appendBytes, &bytes, kWidth, kHeight)
          : cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(kWidth),
                                       static_cast<int>(kHeight));
  cairo_t* cr = cairo_create(surface);
  draw(cr, story);
  cairo_destroy(cr);
  if (extension == ".png") cairo_surface_write_to_png_stream(surface, appendBytes, &bytes);
  cairo_surface_finish(surface);
  const cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("cannot draw the plot " + path.string() + ": " +
                             cairo_status_to_string(status));
  }
  writeFileAtomically(path, extension == ".svg" ? canonicalSvgIds(bytes) : bytes);
}

}  // namespace gamecomic::scener
