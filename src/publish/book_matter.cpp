// The pages around the story of a printed book: the end page that pads it to its page count,
// and the cover spread (back cover, spine, front cover) of a book whose cover is printed
// apart from its interior.
#include <glib.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/math.h"
#include "core/text.h"
#include "publish/page_painter.h"
#include "publish/pango_text.h"

namespace gamecomic::publish {
namespace {

// The area a print shop prints its barcode in, in the back cover's lower outside corner
// (2 x 1.2 in, as KDP and IngramSpark ask), inside the live area.
constexpr double kBarcodeWidth = 2 * 72;
constexpr double kBarcodeHeight = 1.2 * 72;

std::string hexOf(const Color& color) {
  char hex[8];
  g_snprintf(hex, sizeof hex, "%02x%02x%02x", static_cast<int>(color.r * 255),
             static_cast<int>(color.g * 255), static_cast<int>(color.b * 255));
  return hex;
}

// Text in a box: the layout at the box's width, drawn from its top left.
void showText(cairo_t* cr, PangoLayout* layout, const Rect& box, const Color& ink) {
  pango_layout_set_width(layout, static_cast<int>(box.width * PANGO_SCALE));
  setColor(cr, ink);
  cairo_move_to(cr, box.x, box.y);
  pango_cairo_show_layout(cr, layout);
}

// "Played on 14 March 2026" for the session's date; "" when it is unknown.
std::string playedWords(const std::string& date) {
  static const char* const kMonths[] = {"January",   "February", "March",    "April",
                                        "May",       "June",     "July",     "August",
                                        "September", "October",  "November", "December"};
  if (!isIsoDate(date)) return "";
  const int month = std::stoi(date.substr(5, 2));
  const int day = std::stoi(date.substr(8, 2));
  return "Played on " + std::to_string(day) + " " + kMonths[month - 1] + " " + date.substr(0, 4);
}

// The largest size up to `size` at which the layout fits the box's height.
double fitSize(PangoLayout* layout, const std::string& families, double size, bool bold,
               const Rect& box) {
  for (; size > 6; size -= 0.5) {
    PangoFontDescription* d = pango_font_description_from_string(families.c_str());
    pango_font_description_set_absolute_size(d, size * PANGO_SCALE);
    pango_font_description_set_weight(d, bold ? PANGO_WEIGHT_BOLD : PANGO_WEIGHT_NORMAL);
    pango_layout_set_font_description(layout, d);
    pango_font_description_free(d);
    pango_layout_set_width(layout, static_cast<int>(box.width * PANGO_SCALE));
    if (extentOf(layout).height <= box.height) break;
  }
  return size;
}

}  // namespace

std::string PagePainter::creditsMarkup() const {
  std::string credits = "<span foreground=\"#" + hexOf(style_.titleAccent) + "\" weight=\"bold\">" +
                        xmlEscaped(levelOfDetailTitle(book_.levelOfDetail)) + "</span>";
  const std::string played = playedWords(book_.date);
  if (!played.empty())
    credits += "\n<span size=\"smaller\" weight=\"normal\">" + xmlEscaped(played) + "</span>";
  return credits;
}

std::string PagePainter::summary() const {
  std::string text = storyWords(book_);
  // Where its scenes are, each place once: "In the courtyard, in the hangar and in the armory."
  std::vector<std::string> scenes;
  std::set<std::string> said;
  for (const PanelScene& scene : book_.scenes) {
    if (scene.title.empty() || !said.insert(scene.title).second) continue;
    scenes.push_back(scene.title);
    if (scenes.size() > 1 && scenes.back().starts_with("In ")) scenes.back()[0] = 'i';
  }
  if (!scenes.empty()) {
    const std::string last = scenes.back();
    scenes.pop_back();
    text += " " + (scenes.empty() ? last : join(scenes, ", ") + " and " + last) + ".";
  }
  return text;
}

void PagePainter::paintEndPage(cairo_t* cr) const {
  const Rect& live = book_.geometry.live;
  const Color& ink = style_.lettering.ink;
  LayoutPtr end =
      makeLayout(cr, "The end", familyList(style_.lettering, style_.titleFont), 36, true, true);
  pango_layout_set_alignment(end.get(), PANGO_ALIGN_CENTER);
  const Rect heading{live.x, live.y + live.height * 0.3, live.width, 60};
  showText(cr, end.get(), heading, ink);

  // The details, as on the cover, in the book's ink on its paper.
  std::string credits = creditsMarkup();
  const std::string accent = hexOf(style_.titleAccent);
  const std::string inkHex = hexOf(ink);
  for (size_t at = 0; (at = credits.find(accent, at)) != std::string::npos; at += inkHex.size())
    credits.replace(at, accent.size(), inkHex);
  LayoutPtr details =
      makeLayout(cr, "", familyList(style_.lettering, style_.lettering.font), 10, false, false);
  pango_layout_set_markup(details.get(), credits.c_str(), -1);
  pango_layout_set_alignment(details.get(), PANGO_ALIGN_CENTER);
  showText(cr, details.get(),
           Rect{live.x + live.width * 0.1, heading.bottom() + 12, live.width * 0.8, 0}, ink);

  LayoutPtr made = makeLayout(cr, "Made with GameComic from a recorded game session",
                              familyList(style_.lettering, style_.lettering.font), 8, false, false);
  pango_layout_set_alignment(made.get(), PANGO_ALIGN_CENTER);
  showText(cr, made.get(), Rect{live.x, live.bottom() - 20, live.width, 20}, ink);
}

void PagePainter::paintCastPage(cairo_t* cr, const BookPage& page,
                                const PanelRaster& raster) const {
  const Rect& live = book_.geometry.live;
  const Color& ink = style_.lettering.ink;
  LayoutPtr heading =
      makeLayout(cr, "The cast", familyList(style_.lettering, style_.titleFont), 28, true, true);
  pango_layout_set_alignment(heading.get(), PANGO_ALIGN_CENTER);
  showText(cr, heading.get(), Rect{live.x, live.y, live.width, 0}, ink);
  for (const BookPanel& portrait : page.art) {
    paintPanel(cr, portrait, raster);
    LayoutPtr name =
        makeLayout(cr, portrait.description, familyList(style_.lettering, style_.lettering.font),
                   12, true, style_.lettering.upperCase);
    pango_layout_set_alignment(name.get(), PANGO_ALIGN_CENTER);
    pango_layout_set_ellipsize(name.get(), PANGO_ELLIPSIZE_END);
    const Rect& r = portrait.rect;
    showText(cr, name.get(), Rect{r.x - 6, r.bottom() + 5, r.width + 12, 0}, ink);
  }
}

void PagePainter::paintCoverSpread(cairo_t* cr, const BookPage& title, double spine,
                                   const PanelRaster& raster) const {
  const PageGeometry& g = book_.geometry;
  const double width = 2 * g.width + spine;
  cairo_save(cr);
  cairo_rectangle(cr, -g.bleed, -g.bleed, width + 2 * g.bleed, g.height + 2 * g.bleed);
  setColor(cr, style_.titleBackground);
  cairo_fill(cr);
  const double backX = g.rightToLeft ? g.width + spine : 0;
  const double frontX = g.rightToLeft ? 0 : g.width + spine;

  // The front cover: the title page, its bleed clipped at the spine.
  cairo_save(cr);
  cairo_rectangle(cr, g.rightToLeft ? -g.bleed : frontX, -g.bleed, g.width + g.bleed,
                  g.height + 2 * g.bleed);
  cairo_clip(cr);
  cairo_translate(cr, frontX, 0);
  paint(cr, title, raster);
  cairo_restore(cr);

  // The back cover: the title, a picture of the story, the book's summary, its details; the
  // lower outside corner left clear for the print shop's barcode.
  const Rect& live = g.live;
  const Rect back{backX + live.x, live.y, live.width, live.height};
  const std::string heading = book_.title.empty() ? "A GameComic" : book_.title;
  LayoutPtr name =
      makeLayout(cr, heading, familyList(style_.lettering, style_.titleFont), 22, true, true);
  pango_layout_set_auto_dir(name.get(), FALSE);
  showText(cr, name.get(), back, style_.titleAccent);
  double textTop = back.y + extentOf(name.get()).height + 18;
  if (title.art.size() > 1) {
    BookPanel picture = title.art[1];
    picture.rect.x += backX;
    picture.rect.y = std::max(picture.rect.y, textTop - 6);
    cairo_rectangle(cr, picture.rect.x - 3, picture.rect.y - 3, picture.rect.width + 6,
                    picture.rect.height + 6);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill(cr);
    paintPanel(cr, picture, raster);
    textTop = picture.rect.bottom() + 18;
  }
  LayoutPtr details =
      makeLayout(cr, "", familyList(style_.lettering, style_.lettering.font), 10, true, false);
  pango_layout_set_markup(details.get(), creditsMarkup().c_str(), -1);
  const double detailsWidth = back.width - kBarcodeWidth - 12;
  pango_layout_set_width(details.get(), static_cast<int>(detailsWidth * PANGO_SCALE));
  const double detailsHeight = extentOf(details.get()).height;
  const double detailsX = g.rightToLeft ? back.right() - detailsWidth : back.x;
  showText(cr, details.get(), Rect{detailsX, back.bottom() - detailsHeight, detailsWidth, 0},
           style_.titleInk);
  LayoutPtr text = makeLayout(cr, summary(), familyList(style_.lettering, style_.lettering.font),
                              16, false, false);
  const Rect textBox{back.x, textTop, back.width,
                     std::max(24.0, back.bottom() - kBarcodeHeight - 12 - textTop)};
  fitSize(text.get(), familyList(style_.lettering, style_.lettering.font), 16, false, textBox);
  showText(cr, text.get(), textBox, style_.titleInk);

  // The spine: the title along it, read from the top, where there is room for letters.
  if (spine >= 9) {
    const double size = std::min(spine * 0.6, 14.0);
    LayoutPtr along =
        makeLayout(cr, heading, familyList(style_.lettering, style_.titleFont), size, true, true);
    pango_layout_set_auto_dir(along.get(), FALSE);
    pango_layout_set_width(along.get(), static_cast<int>((g.height - 72) * PANGO_SCALE));
    pango_layout_set_ellipsize(along.get(), PANGO_ELLIPSIZE_END);
    pango_layout_set_alignment(along.get(), PANGO_ALIGN_CENTER);
    const double lineHeight = extentOf(along.get()).height;
    cairo_save(cr);
    cairo_translate(cr, g.width + spine / 2 + lineHeight / 2, 36);
    cairo_rotate(cr, kPi / 2);
    setColor(cr, style_.titleAccent);
    cairo_move_to(cr, 0, 0);
    pango_cairo_show_layout(cr, along.get());
    cairo_restore(cr);
  }
  cairo_restore(cr);
}

}  // namespace gamecomic::publish
