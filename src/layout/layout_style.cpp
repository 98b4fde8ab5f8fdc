// Reading the [page] and [layout] sections, with lengths and page sizes spelled as in print CSS.
#include "layout/layout_style.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>

#include "core/text.h"

namespace gamecomic::layout {
namespace {

constexpr double kPointsPerInch = 72.0;
constexpr double kPointsPerMm = 72.0 / 25.4;

struct NamedSize {
  double width;  // points, portrait
  double height;
};

const std::map<std::string, NamedSize>& namedSizes() {
  static const std::map<std::string, NamedSize> sizes = {
      {"us-comic", {6.625 * kPointsPerInch, 10.25 * kPointsPerInch}},
      {"letter", {8.5 * kPointsPerInch, 11 * kPointsPerInch}},
      {"legal", {8.5 * kPointsPerInch, 14 * kPointsPerInch}},
      {"a3", {297 * kPointsPerMm, 420 * kPointsPerMm}},
      {"a4", {210 * kPointsPerMm, 297 * kPointsPerMm}},
      {"a5", {148 * kPointsPerMm, 210 * kPointsPerMm}},
      {"b5", {176 * kPointsPerMm, 250 * kPointsPerMm}},
      {"b6", {125 * kPointsPerMm, 176 * kPointsPerMm}},
      {"jis-b5", {182 * kPointsPerMm, 257 * kPointsPerMm}},
      {"jis-b6", {128 * kPointsPerMm, 182 * kPointsPerMm}},
  };
  return sizes;
}

std::string lower(std::string text) {
  for (auto& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string word; in >> word;) out.push_back(word);
  return out;
}

// The most bleed or slug a page takes: printers trim a few millimetres, and book.xml's reader
// refuses more than ten inches.
constexpr double kMaxTrimmedPoints = 72;

double readLength(StrictTable& table, const std::string& key, double fallback, double max = 1e9) {
  if (!table.has(key)) {
    table.string(key, "");
    return fallback;
  }
  const std::string text = table.string(key, "");
  double points = 0;
  if (!parseLength(text, points) || points < 0) {
    table.fail(key, "'" + text + "' is not a length such as 0.125in, 3mm or 9pt");
  }
  if (points > max) {
    table.fail(
        key, "'" + text + "' is more than a page takes (" + formatNumber(max / 72) + "in at most)");
  }
  return points;
}

// CSS `size`: a name ("A4", "us-comic"), optionally "landscape"/"portrait", or two lengths.
void readSize(StrictTable& page, PageGeometry& geometry) {
  const std::string text = page.string("size", "us-comic");
  const auto parts = words(text);
  std::vector<std::string> names;
  for (const auto& [name, size] : namedSizes()) names.push_back(name);
  double width = 0;
  double height = 0;
  if (parts.size() == 2 && parseLength(parts[0], width) && parseLength(parts[1], height)) {
    if (width < 72 || height < 72 || width > 14400 || height > 14400) {
      page.fail("size", "page sides must be between 1in and 200in");
    }
  } else if (!parts.empty() && parts.size() <= 2) {
    const auto found = namedSizes().find(lower(parts[0]));
    if (found == namedSizes().end()) {
      page.fail("size", "unknown page size '" + parts[0] + "'" +
                            didYouMean(lower(parts[0]), names) + "; known: " + join(names, ", ") +
                            ", or two lengths");
    }
    width = found->second.width;
    height = found->second.height;
    if (parts.size() == 2) {
      const std::string orientation = lower(parts[1]);
      if (orientation == "landscape") {
        std::swap(width, height);
      } else if (orientation != "portrait") {
        page.fail("size", "'" + parts[1] + "' is not 'portrait' or 'landscape'");
      }
    }
  } else {
    page.fail("size", "expected a page size name or two lengths, such as \"6.625in 10.25in\"");
  }
  geometry.width = width;
  geometry.height = height;
}

}  // namespace

LayoutStyle readLayoutStyle(const StyleSheet& sheet) {
  LayoutStyle style;
  PageGeometry& geometry = style.geometry;

  StrictTable page = sheet.section("page");
  readSize(page, geometry);
  geometry.bleed = readLength(page, "bleed", 9, kMaxTrimmedPoints);
  // CSS margin shorthand: one to four lengths, top right bottom left.
  const std::string marginText = page.string("margin", "0.375in");
  std::vector<double> margin;
  for (const auto& word : words(marginText)) {
    double points = 0;
    if (!parseLength(word, points) || points < 0) {
      page.fail("margin", "'" + word + "' is not a length such as 0.5in or 12mm");
    }
    margin.push_back(points);
  }
  if (margin.empty() || margin.size() > 4) page.fail("margin", "expected one to four lengths");
  const double top = margin[0];
  const double right = margin.size() > 1 ? margin[1] : top;
  const double bottom = margin.size() > 2 ? margin[2] : top;
  const double left = margin.size() > 3 ? margin[3] : right;
  geometry.live = Rect{left, top, geometry.width - left - right, geometry.height - top - bottom};
  if (geometry.live.width < 72 || geometry.live.height < 72) {
    page.fail("margin", "the margins leave less than 1in of live area");
  }
  const std::string marks = page.choice("marks", "none", {"none", "crop"});
  geometry.cropMarks = marks == "crop";
  geometry.slug = geometry.cropMarks ? readLength(page, "slug", 18, kMaxTrimmedPoints) : 0;
  if (!geometry.cropMarks) page.string("slug", "");
  geometry.rightToLeft = page.choice("direction", "ltr", {"ltr", "rtl"}) == "rtl";
  geometry.grayscale = page.choice("color", "color", {"color", "gray"}) == "gray";
  geometry.outsideBleed = page.choice("bleed-edges", "all", {"all", "outside"}) == "outside";
  geometry.separateCover = page.choice("cover", "inside", {"inside", "separate"}) == "separate";
  geometry.paperThickness = readLength(page, "paper-thickness", geometry.paperThickness);
  if (geometry.paperThickness <= 0 || geometry.paperThickness > 7.2)
    page.fail("paper-thickness", "a page of paper is more than 0 and at most 0.1in thick");
  geometry.safeMargin = readLength(page, "safe-margin", 0, kMaxTrimmedPoints);
  if (std::min({left, top, right, bottom}) < geometry.safeMargin) {
    page.fail("safe-margin",
              "the margins reach into the safe margin, where words may be cut: "
              "make every margin at least as wide");
  }
  page.finish();

  StrictTable layout = sheet.section("layout");
  style.panelsPerRow = static_cast<int>(layout.integer("panels-per-row", 4, {1, 8}));
  style.rowsPerPage = static_cast<int>(layout.integer("rows-per-page", 4, {1, 12}));
  style.gutter = readLength(layout, "gutter", 9);
  style.bigMin = layout.number("big-min", 1.2, {1, 4});
  style.bigMax = layout.number("big-max", 2.0, {style.bigMin, 4});
  style.smallMin = layout.number("small-min", 0.7, {0.2, 1});
  style.smallMax = layout.number("small-max", 1.0, {style.smallMin, 1});
  style.neutralMin = layout.number("neutral-min", 0.7, {0.2, 1});
  style.neutralMax = layout.number("neutral-max", 2.0, {1, 4});
  style.tries = static_cast<int>(layout.integer("tries", 8, {1, 1000}));
  style.sceneStartsRow = layout.boolean("scene-starts-row", true);
  style.titlePage = layout.boolean("title-page", true);
  style.pageNumbers = layout.boolean("page-numbers", true);
  style.padPagesTo = static_cast<int>(layout.integer("pad-pages-to", 1, {1, 64}));
  style.minPages = static_cast<int>(layout.integer("min-pages", 0, {0, 1000}));
  layout.finish();
  if (style.gutter * (style.panelsPerRow - 1) >= geometry.live.width * 0.8 ||
      style.gutter * (style.rowsPerPage - 1) >= geometry.live.height * 0.8) {
    throw InputError(sheet.section("layout").loc("gutter"),
                     "the gutters leave no room for panels on this page");
  }
  return style;
}

}  // namespace gamecomic::layout
