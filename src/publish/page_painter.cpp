// The page painter: everything on a page is drawn here, once, for every output surface.
#include "publish/page_painter.h"

#include <glib.h>
#include <pango/pangocairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>
#include <set>
#include <sstream>

#include "core/hash.h"
#include "core/math.h"
#include "core/random.h"
#include "core/text.h"
#include "publish/pango_text.h"

namespace gamecomic::publish {
namespace {

// A shadow on the title page's background, drawn opaque: a print shop asks for a cover
// without transparency.
Color darkened(const Color& background, double shade) {
  return Color{background.r * (1 - shade), background.g * (1 - shade), background.b * (1 - shade)};
}

// The narrowest width that keeps the number of lines: balanced lines make the block of text
// round (widest in the middle lines when centred), as lettering is.
void balanceLines(PangoLayout* layout, double width) {
  pango_layout_set_width(layout, static_cast<int>(width * PANGO_SCALE));
  const int lines = pango_layout_get_line_count(layout);
  if (lines <= 1) {
    pango_layout_set_width(layout, -1);
    return;
  }
  double low = width * 0.4;
  double high = width;
  for (int step = 0; step < 10; ++step) {
    const double middle = (low + high) / 2;
    pango_layout_set_width(layout, static_cast<int>(middle * PANGO_SCALE));
    if (pango_layout_get_line_count(layout) > lines) {
      low = middle;
    } else {
      high = middle;
    }
  }
  pango_layout_set_width(layout, static_cast<int>(high * PANGO_SCALE));
}

void ellipsePath(cairo_t* cr, double cx, double cy, double rx, double ry) {
  cairo_save(cr);
  cairo_translate(cr, cx, cy);
  cairo_scale(cr, rx, ry);
  cairo_new_sub_path(cr);
  cairo_arc(cr, 0, 0, 1, 0, 2 * kPi);
  cairo_restore(cr);
}

// A wedge from the body's edge to the tip, as a closed sub-path.
void tailPath(cairo_t* cr, double cx, double cy, double rx, double ry, Point tip, double spread) {
  const double angle = std::atan2((tip.y - cy) / ry, (tip.x - cx) / rx);
  const double a0 = angle - spread;
  const double a1 = angle + spread;
  const double x0 = cx + rx * 0.85 * std::cos(a0), y0 = cy + ry * 0.85 * std::sin(a0);
  const double x1 = cx + rx * 0.85 * std::cos(a1), y1 = cy + ry * 0.85 * std::sin(a1);
  // Slightly curved sides, bent the same way, as a letterer's pen does.
  const double mx = (x0 + tip.x) / 2, my = (y0 + tip.y) / 2;
  const double nx = (x1 + tip.x) / 2, ny = (y1 + tip.y) / 2;
  const double bend = 0.12;
  const double dx = tip.x - cx, dy = tip.y - cy;
  cairo_new_sub_path(cr);
  cairo_move_to(cr, x0, y0);
  cairo_curve_to(cr, mx - dy * bend, my + dx * bend, mx - dy * bend, my + dx * bend, tip.x, tip.y);
  cairo_curve_to(cr, nx - dy * bend, ny + dx * bend, nx - dy * bend, ny + dx * bend, x1, y1);
  cairo_close_path(cr);
}

bool insideEllipse(Point p, double cx, double cy, double rx, double ry) {
  const double u = (p.x - cx) / rx, v = (p.y - cy) / ry;
  return u * u + v * v <= 1.0;
}

// Outline then fill with the same path: overlapping sub-paths (body, tail, bumps) read as one
// shape with one outline.
void inkShape(cairo_t* cr, const LetteringStyle& lettering, const Color& fill, bool dashed) {
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_width(cr, lettering.line * 2);
  if (dashed) {
    const double dashes[] = {lettering.line * 4, lettering.line * 3};
    cairo_set_dash(cr, dashes, 2, 0);
  }
  setColor(cr, lettering.ink);
  cairo_stroke_preserve(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  setColor(cr, fill);
  cairo_fill(cr);
}

// lines: where the lines drawn are noted, or nullptr.
void paintLines(cairo_t* cr, PangoLayout* layout, double cx, double cy, const Color& ink,
                std::vector<DrawnLine>* lines, bool draw = true) {
  const Extent extent = extentOf(layout);
  PangoRectangle logical;
  pango_layout_get_extents(layout, nullptr, &logical);
  cairo_save(cr);
  setColor(cr, ink);
  cairo_move_to(cr, cx - extent.width / 2 - logical.x / double(PANGO_SCALE),
                cy - extent.height / 2);
  if (lines) collectLines(cr, layout, *lines);
  if (draw) pango_cairo_show_layout(cr, layout);
  cairo_restore(cr);
}

}  // namespace

std::string levelOfDetailTitle(int level) {
  switch (level) {
    case 1:
      return "The highlights";
    case 2:
      return "The short telling";
    case 3:
      return "The full story";
    case 4:
      return "Every moment";
    default:
      return "A telling of its own";
  }
}

std::string levelOfDetailPhrase(int level) {
  std::string phrase = levelOfDetailTitle(level);
  phrase[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(phrase[0])));
  return phrase;
}

std::string storyWords(const Book& book) {
  const std::string place = placeWords(book.levelName, book.map);
  return bidiIsolated(book.povName.empty() ? book.pov : book.povName) + "'s story" +
         (place.empty() ? "" : " in " + place) + ", " + levelOfDetailPhrase(book.levelOfDetail) +
         ".";
}

PagePainter::PagePainter(const Book& book, const PublishStyle& style) : book_(book), style_(style) {
  PangoFontMap* fontMap = pango_cairo_font_map_get_default();
  PangoContext* context = pango_font_map_create_context(fontMap);
  std::vector<std::string> families = {style.lettering.font, style.lettering.fallback,
                                       style.lettering.soundFont, style.titleFont};
  std::sort(families.begin(), families.end());
  families.erase(std::unique(families.begin(), families.end()), families.end());
  for (const auto& family : families) {
    PangoFontDescription* wanted = pango_font_description_new();
    pango_font_description_set_family(wanted, family.c_str());
    pango_font_description_set_absolute_size(wanted, 10 * PANGO_SCALE);
    PangoFont* font = pango_font_map_load_font(fontMap, context, wanted);
    std::string got;
    if (font) {
      PangoFontDescription* described = pango_font_describe(font);
      got = pango_font_description_get_family(described)
                ? pango_font_description_get_family(described)
                : "";
      pango_font_description_free(described);
      g_object_unref(font);
    }
    if (g_ascii_strcasecmp(got.c_str(), family.c_str()) != 0) {
      warnings_.push_back("font family '" + family + "' of style '" + style.name +
                          "' is not installed; Pango substitutes '" + got + "'");
    }
    pango_font_description_free(wanted);
  }
  g_object_unref(context);
  warnMissingGlyphs();
}

void PagePainter::warnMissingGlyphs() {
  // The characters no installed font has (Pango marks their glyphs unknown and draws a box).
  const std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_A8, 8, 8), &cairo_surface_destroy);
  const std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()),
                                                              &cairo_destroy);
  std::set<std::string> seen;
  std::set<unsigned> missing;
  std::string example;
  for (const BookPage& page : book_.pages) {
    for (const BookRow& row : page.rows) {
      for (const BookPanel& panel : row.panels) {
        for (const Balloon& balloon : panel.balloons) {
          if (!seen.insert(balloon.text).second) continue;
          const LayoutPtr layout =
              makeLayout(cr.get(), balloon.text,
                         familyList(style_.lettering, style_.lettering.font), 10, false, false);
          if (pango_layout_get_unknown_glyphs_count(layout.get()) == 0) continue;
          PangoLayoutIter* iter = pango_layout_get_iter(layout.get());
          do {
            PangoLayoutRun* run = pango_layout_iter_get_run_readonly(iter);
            if (!run) continue;
            for (int g = 0; g < run->glyphs->num_glyphs; ++g) {
              const PangoGlyph glyph = run->glyphs->glyphs[g].glyph;
              if (glyph & PANGO_GLYPH_UNKNOWN_FLAG)
                missing.insert(glyph & ~PANGO_GLYPH_UNKNOWN_FLAG);
            }
          } while (pango_layout_iter_next_run(iter));
          pango_layout_iter_free(iter);
          if (example.empty()) example = balloon.text;
        }
      }
    }
  }
  if (missing.empty()) return;
  std::string codes;
  int listed = 0;
  for (const unsigned code : missing) {
    if (++listed > 8) {
      codes += " …";
      break;
    }
    char name[16];
    std::snprintf(name, sizeof name, "%sU+%04X", codes.empty() ? "" : " ", code);
    codes += name;
  }
  warnings_.push_back(std::to_string(missing.size()) +
                      " characters of the balloons have no glyph in any installed font (" + codes +
                      ", in '" + example +
                      "'), and print as boxes: install a font that has them (Debian's "
                      "fonts-noto-color-emoji for emoji, fonts-symbola for symbols)");
}

cairo_surface_t* rasterizeCrop(cairo_surface_t* image, const BookPanel& panel, double dpi,
                               const Color& paper, bool grayscale) {
  const double wantWidth = panel.rect.width / 72.0 * dpi;
  const double scale = std::min(1.0, wantWidth / panel.crop.width);  // never upsample
  const int width = std::max(1, static_cast<int>(std::lround(panel.crop.width * scale)));
  const int height = std::max(1, static_cast<int>(std::lround(panel.crop.height * scale)));
  cairo_surface_t* raster = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(raster);
  setColor(cr, paper);
  cairo_paint(cr);
  if (scale >= 1.0) {
    // The image's own resolution: a plain copy from the nearest whole pixel.
    cairo_set_source_surface(cr, image, -std::round(panel.crop.x), -std::round(panel.crop.y));
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  } else {
    cairo_scale(cr, width / panel.crop.width, height / panel.crop.height);
    cairo_set_source_surface(cr, image, -panel.crop.x, -panel.crop.y);
    // Bilinear is sharp enough down to half size and much cheaper than GOOD's convolution.
    cairo_pattern_set_filter(cairo_get_source(cr),
                             scale >= 0.5 ? CAIRO_FILTER_BILINEAR : CAIRO_FILTER_GOOD);
  }
  cairo_paint(cr);
  cairo_destroy(cr);
  cairo_surface_flush(raster);
  if (grayscale) {
    unsigned char* data = cairo_image_surface_get_data(raster);
    const int stride = cairo_image_surface_get_stride(raster);
    for (int y = 0; y < height; ++y) {
      auto* row = reinterpret_cast<uint32_t*>(data + static_cast<ptrdiff_t>(y) * stride);
      for (int x = 0; x < width; ++x) {
        const uint32_t p = row[x];
        const uint32_t luma =
            (((p >> 16) & 0xff) * 77 + ((p >> 8) & 0xff) * 150 + (p & 0xff) * 29) >> 8;
        row[x] = 0xff000000u | (luma << 16) | (luma << 8) | luma;
      }
    }
    cairo_surface_mark_dirty(raster);
  }
  return raster;
}

void PagePainter::paint(cairo_t* cr, const BookPage& page, const PanelRaster& raster) const {
  const PageGeometry& g = book_.geometry;
  cairo_save(cr);
  const double out = g.bleed;
  cairo_rectangle(cr, -out, -out, g.width + 2 * out, g.height + 2 * out);
  setColor(cr, page.kind == PageKind::kTitle ? style_.titleBackground : style_.paper);
  cairo_fill(cr);
  if (page.kind == PageKind::kTitle) {
    paintTitlePage(cr, page, raster);
  } else if (page.kind == PageKind::kEnd) {
    paintEndPage(cr);
  } else if (page.kind == PageKind::kCast) {
    paintCastPage(cr, page, raster);
  } else if (page.kind == PageKind::kStory) {
    for (const auto& row : page.rows) {
      for (const auto& panel : row.panels) paintPanel(cr, panel, raster);
    }
    // Balloons last: a tail may reach over a gutter toward its speaker.
    for (const auto& row : page.rows) {
      for (const auto& panel : row.panels) {
        for (const auto& balloon : panel.balloons) paintBalloon(cr, balloon);
      }
    }
    paintFolio(cr, page);
  }
  cairo_restore(cr);
}

void PagePainter::paintPanel(cairo_t* cr, const BookPanel& panel, const PanelRaster& raster) const {
  cairo_surface_t* pixels = raster(panel);
  const Rect& r = panel.rect;
  cairo_save(cr);
  cairo_rectangle(cr, r.x, r.y, r.width, r.height);
  cairo_clip(cr);
  cairo_translate(cr, r.x, r.y);
  cairo_scale(cr, r.width / cairo_image_surface_get_width(pixels),
              r.height / cairo_image_surface_get_height(pixels));
  cairo_set_source_surface(cr, pixels, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_GOOD);
  cairo_paint(cr);
  cairo_restore(cr);
  if (style_.border > 0) {
    cairo_save(cr);
    cairo_rectangle(cr, r.x, r.y, r.width, r.height);
    cairo_set_line_width(cr, style_.border);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
    setColor(cr, style_.borderColor);
    cairo_stroke(cr);
    cairo_restore(cr);
  }
}

void PagePainter::paintBalloon(cairo_t* cr, const Balloon& balloon) const {
  const LetteringStyle& lettering = style_.lettering;
  const Rect& box = balloon.box;
  if (box.empty()) return;
  const double cx = box.x + box.width / 2;
  const double cy = box.y + box.height / 2;
  const double rx = box.width / 2;
  const double ry = box.height / 2;
  cairo_save(cr);

  if (balloon.kind == BalloonKind::kSound) {
    // A sound effect: big outlined letters, tilted, filling its box.
    LayoutPtr layout = makeLayout(cr, balloon.text, familyList(lettering, lettering.soundFont), 20,
                                  true, lettering.upperCase);
    const Extent extent = extentOf(layout.get());
    const double tilt = -0.12;
    const double fit =
        std::min(box.width / (extent.width * std::cos(-tilt) + extent.height * std::sin(-tilt)),
                 box.height / (extent.height * std::cos(-tilt) + extent.width * std::sin(-tilt)));
    cairo_translate(cr, cx, cy);
    cairo_rotate(cr, tilt);
    cairo_scale(cr, fit, fit);
    // The outline first, then the letters as real text over it, for search and copy.
    cairo_move_to(cr, -extent.width / 2, -extent.height / 2);
    pango_cairo_layout_path(cr, layout.get());
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_width(cr, 6.0 / fit);
    setColor(cr, lettering.soundOutline);
    cairo_stroke(cr);
    setColor(cr, lettering.soundFill);
    cairo_move_to(cr, -extent.width / 2, -extent.height / 2);
    if (lettering_ && wordsDrawn_) collectLines(cr, layout.get(), *lettering_);
    pango_cairo_show_layout(cr, layout.get());
    cairo_restore(cr);
    return;
  }

  // The text block first: its size decides nothing about the box (the letterer sized that),
  // only the font size, shrunk until the text fits.
  const bool boxed = balloon.kind == BalloonKind::kCaption;
  const double inner = boxed ? 1.0 : balloon.kind == BalloonKind::kShout ? 0.62 : 0.74;
  double size = balloon.fontSize > 0 ? balloon.fontSize : lettering.size;
  // A caption's padding grows and shrinks with its letters, as the letterer sized its box.
  const double padding = boxed ? lettering.padding * size / std::max(lettering.size, 1e-9) : 0;
  const double textWidth = std::max(4.0, box.width * inner - 2 * padding);
  const double textHeight = std::max(4.0, box.height * inner - 2 * padding);
  LayoutPtr layout;
  for (;;) {
    layout = makeLayout(cr, balloon.text, familyList(lettering, lettering.font), size,
                        lettering.weight == "bold", lettering.upperCase);
    pango_layout_set_alignment(layout.get(), boxed ? PANGO_ALIGN_LEFT : PANGO_ALIGN_CENTER);
    pango_layout_set_width(layout.get(), static_cast<int>(textWidth * PANGO_SCALE));
    // Lines break between words; a word too wide shrinks the letters rather than being cut,
    // and only at the smallest size may it be broken.
    pango_layout_set_wrap(layout.get(), PANGO_WRAP_WORD);
    const Extent extent = extentOf(layout.get());
    if (extent.height <= textHeight && extent.width <= textWidth + 0.5) break;
    if (size <= lettering.minSize) {
      pango_layout_set_wrap(layout.get(), PANGO_WRAP_WORD_CHAR);
      if (extentOf(layout.get()).height > textHeight + 0.5) overfull_.insert(balloon.text);
      break;
    }
    size = std::max(lettering.minSize, size - 0.5);
  }
  if (!boxed) balanceLines(layout.get(), textWidth);

  cairo_new_path(cr);
  const bool hasTail = balloon.tail && !boxed && !insideEllipse(*balloon.tail, cx, cy, rx, ry);
  switch (balloon.kind) {
    case BalloonKind::kCaption:
      cairo_rectangle(cr, box.x, box.y, box.width, box.height);
      inkShape(cr, lettering, lettering.caption, false);
      break;
    case BalloonKind::kShout: {
      // A burst: spikes around the ellipse, irregular but the same every time for this text.
      Rng rng(ContentHash().add(balloon.text).value());
      const int spikes = 18;
      cairo_new_sub_path(cr);
      for (int i = 0; i < spikes * 2; ++i) {
        const double angle = kPi * i / spikes;
        const double reach = i % 2 == 0 ? rng.uniform(1.0, 1.12) : rng.uniform(0.78, 0.84);
        const double x = cx + rx * reach * std::cos(angle);
        const double y = cy + ry * reach * std::sin(angle);
        if (i == 0) {
          cairo_move_to(cr, x, y);
        } else {
          cairo_line_to(cr, x, y);
        }
      }
      cairo_close_path(cr);
      if (hasTail) tailPath(cr, cx, cy, rx, ry, *balloon.tail, 0.16);
      inkShape(cr, lettering, lettering.balloon, false);
      break;
    }
    case BalloonKind::kThought: {
      // A cloud of bumps, and a trail of shrinking bubbles toward the thinker.
      const int bumps = std::max(8, static_cast<int>((rx + ry) * kPi / std::max(6.0, ry * 0.55)));
      ellipsePath(cr, cx, cy, rx * 0.86, ry * 0.86);
      for (int i = 0; i < bumps; ++i) {
        const double angle = 2 * kPi * i / bumps;
        const double bx = cx + rx * 0.8 * std::cos(angle);
        const double by = cy + ry * 0.8 * std::sin(angle);
        const double radius = std::min(rx, ry) * 0.3;
        cairo_new_sub_path(cr);
        cairo_arc(cr, bx, by, radius, 0, 2 * kPi);
      }
      inkShape(cr, lettering, lettering.balloon, false);
      if (hasTail) {
        const Point tip = *balloon.tail;
        const double angle = std::atan2((tip.y - cy) / ry, (tip.x - cx) / rx);
        const Point edge{cx + rx * std::cos(angle), cy + ry * std::sin(angle)};
        for (int i = 0; i < 3; ++i) {
          const double t = (i + 1) / 3.5;
          const double radius = std::min(rx, ry) * (0.16 - 0.04 * i);
          cairo_new_path(cr);
          cairo_arc(cr, edge.x + (tip.x - edge.x) * t, edge.y + (tip.y - edge.y) * t, radius, 0,
                    2 * kPi);
          inkShape(cr, lettering, lettering.balloon, false);
        }
      }
      break;
    }
    case BalloonKind::kSpeech:
    case BalloonKind::kWhisper:
    default:
      ellipsePath(cr, cx, cy, rx, ry);
      if (hasTail) tailPath(cr, cx, cy, rx, ry, *balloon.tail, 0.2);
      inkShape(cr, lettering, lettering.balloon, balloon.kind == BalloonKind::kWhisper);
      break;
  }

  if (boxed) {
    const Extent extent = extentOf(layout.get());
    setColor(cr, lettering.ink);
    cairo_move_to(cr, box.x + padding, cy - extent.height / 2);
    if (lettering_) collectLines(cr, layout.get(), *lettering_);
    if (wordsDrawn_) pango_cairo_show_layout(cr, layout.get());
  } else {
    paintLines(cr, layout.get(), cx, cy, lettering.ink, lettering_, wordsDrawn_);
  }
  cairo_restore(cr);
}

std::vector<std::string> PagePainter::warnings() const {
  std::vector<std::string> all = warnings_;
  for (const std::string& text : overfull_) {
    std::vector<std::string> first;
    std::istringstream in(text);
    for (std::string word; in >> word;) first.push_back(word);
    const size_t count = first.size();
    if (count > 6) first.resize(6);
    all.push_back("the words \"" + join(first, " ") + (count > 6 ? "\u2026" : "") + "\" (" +
                  std::to_string(count) + " words) do not fit their balloon even at " +
                  formatNumber(style_.lettering.minSize) +
                  "pt and run over the picture: shorten them, or give the style a smaller "
                  "[lettering] min-size");
  }
  return all;
}

void PagePainter::paintFolio(cairo_t* cr, const BookPage& page) const {
  if (page.number <= 0) return;
  const PageGeometry& g = book_.geometry;
  // Between the live area and the safe margin (the trim without one).
  const double band = g.height - g.safeMargin - g.live.bottom();
  if (band < 8) return;
  const double size = std::min(9.0, band * 0.45);
  LayoutPtr layout =
      makeLayout(cr, std::to_string(page.number),
                 familyList(style_.lettering, style_.lettering.font), size, true, false);
  paintLines(cr, layout.get(), g.live.x + g.live.width / 2, g.live.bottom() + band / 2,
             style_.lettering.ink, nullptr);
}

void PagePainter::paintTitlePage(cairo_t* cr, const BookPage& page,
                                 const PanelRaster& raster) const {
  const PageGeometry& g = book_.geometry;
  const Rect& live = g.live;
  const std::string families = familyList(style_.lettering, style_.titleFont);

  // The title, as a comic's logo: outlined letters in the accent colour, with a drop shadow.
  // Its last two words are bound by a no-break space, so no word or number is left alone on
  // the last line ("level 4").
  std::string title = book_.title.empty() ? "A GameComic" : book_.title;
  const size_t lastSpace = title.rfind(' ');
  if (lastSpace != std::string::npos && title.find(' ') < lastSpace)
    title.replace(lastSpace, 1, "\u00a0");
  LayoutPtr logo = makeLayout(cr, title, families, 40, true, true);
  // The title's words are ours, left to right, whatever the first letter of a name in it.
  pango_layout_set_auto_dir(logo.get(), FALSE);
  pango_context_set_base_dir(pango_layout_get_context(logo.get()), PANGO_DIRECTION_LTR);
  pango_layout_context_changed(logo.get());
  pango_layout_set_alignment(logo.get(), PANGO_ALIGN_CENTER);
  const double titleBand = live.height * 0.2;
  double size = 40;
  for (;;) {
    pango_layout_set_font_description(logo.get(), nullptr);
    PangoFontDescription* d = pango_font_description_from_string(families.c_str());
    pango_font_description_set_absolute_size(d, size * PANGO_SCALE);
    pango_font_description_set_weight(d, PANGO_WEIGHT_BOLD);
    pango_layout_set_font_description(logo.get(), d);
    pango_font_description_free(d);
    pango_layout_set_width(logo.get(), static_cast<int>(live.width * PANGO_SCALE));
    const Extent e = extentOf(logo.get());
    if ((e.height <= titleBand * 0.9 && pango_layout_get_line_count(logo.get()) <= 3) || size <= 10)
      break;
    size -= 2;
  }
  const Extent logoExtent = extentOf(logo.get());
  const double logoY = live.y + (titleBand - logoExtent.height) / 2;
  // A drop shadow, a black outline, then the letters as real text (found by search and copy).
  cairo_save(cr);
  const double shadow = size * 0.06;
  cairo_move_to(cr, live.x + shadow, logoY + shadow);
  pango_cairo_layout_path(cr, logo.get());
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_width(cr, size * 0.16);
  setColor(cr, darkened(style_.titleBackground, 0.55));
  cairo_stroke(cr);
  cairo_move_to(cr, live.x, logoY);
  pango_cairo_layout_path(cr, logo.get());
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_stroke(cr);
  setColor(cr, style_.titleAccent);
  cairo_move_to(cr, live.x, logoY);
  pango_cairo_show_layout(cr, logo.get());
  cairo_restore(cr);

  // The cover art, framed in white, tilted a little like a snapshot.
  // (The art after the first is the back cover's, painted with the spread.)
  if (!page.art.empty()) {
    const Rect& r = page.art.front().rect;
    cairo_save(cr);
    cairo_translate(cr, r.x + r.width / 2, r.y + r.height / 2);
    cairo_rotate(cr, -0.02);
    cairo_translate(cr, -(r.x + r.width / 2), -(r.y + r.height / 2));
    const double frame = std::max(3.0, r.width * 0.015);
    cairo_rectangle(cr, r.x - frame + frame, r.y - frame + frame, r.width + 2 * frame,
                    r.height + 2 * frame);
    setColor(cr, darkened(style_.titleBackground, 0.45));
    cairo_fill(cr);
    cairo_rectangle(cr, r.x - frame, r.y - frame, r.width + 2 * frame, r.height + 2 * frame);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill(cr);
    paintPanel(cr, page.art.front(), raster);
    cairo_restore(cr);
  }

  // What this book is for a reader (the level of detail, when it was played), in a caption box
  // under the art.
  const double artBottom = page.art.empty() ? live.y + titleBand : page.art.front().rect.bottom();
  const double boxTop = artBottom + live.height * 0.04;
  const double boxHeight = live.bottom() - boxTop;
  if (boxHeight > 24) {
    const std::string credits = creditsMarkup();
    LayoutPtr layout = makeLayout(cr, "", familyList(style_.lettering, style_.lettering.font),
                                  std::min(18.0, boxHeight / 3), true, false);
    pango_layout_set_markup(layout.get(), credits.c_str(), -1);
    pango_layout_set_alignment(layout.get(), PANGO_ALIGN_CENTER);
    pango_layout_set_width(layout.get(), static_cast<int>((live.width - 24) * PANGO_SCALE));
    const Extent extent = extentOf(layout.get());
    const double height = std::min(boxHeight, extent.height + 16);
    cairo_rectangle(cr, live.x, boxTop, live.width, height);
    setColor(cr, darkened(style_.titleBackground, 0.35));
    cairo_fill(cr);
    setColor(cr, style_.titleInk);
    cairo_move_to(cr, live.x + 12, boxTop + 8);
    pango_cairo_show_layout(cr, layout.get());
  }
}

void PagePainter::paintCropMarks(cairo_t* cr) const {
  const PageGeometry& g = book_.geometry;
  if (!g.cropMarks || g.slug <= 0) return;
  cairo_save(cr);
  cairo_set_line_width(cr, 0.25);
  cairo_set_source_rgb(cr, 0, 0, 0);  // registration black would be the print shop's choice
  const double start = g.bleed + 1;
  const double end = g.bleed + g.slug;
  for (const double x : {0.0, g.width}) {
    for (const double y : {0.0, g.height}) {
      const double sx = x == 0 ? -1 : 1;
      const double sy = y == 0 ? -1 : 1;
      cairo_move_to(cr, x + sx * start, y);
      cairo_line_to(cr, x + sx * end, y);
      cairo_move_to(cr, x, y + sy * start);
      cairo_line_to(cr, x, y + sy * end);
    }
  }
  cairo_stroke(cr);
  cairo_restore(cr);
}

}  // namespace gamecomic::publish
