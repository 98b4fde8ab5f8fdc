// Draws one page of a book with Cairo and Pango, the same on every surface (PDF, SVG, PNG):
// panels, borders, balloons with tails, captions, sound effects, folios and the title page.
#pragma once

#include <cairo.h>

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "artifacts/book.h"
#include "publish/pango_text.h"
#include "publish/publish_style.h"

namespace gamecomic::publish {

// The pixels of a placed panel: its crop, already resampled; drawn scaled onto the panel's
// rectangle. The painter does not own it.
using PanelRaster = std::function<cairo_surface_t*(const BookPanel&)>;

class PagePainter {
 public:
  // Checks that the style's font families are installed; a missing one is a warning naming it.
  PagePainter(const Book& book, const PublishStyle& style);

  // cr's user space must be points with the origin at the trimmed page's top left. Paints
  // the bleed too, so print and screen show the same page.
  void paint(cairo_t* cr, const BookPage& page, const PanelRaster& raster) const;
  // Crop marks in the slug, at the trim's corners.
  void paintCropMarks(cairo_t* cr) const;
  // A printed book's cover as one spread, cr's user space in points with the origin at the
  // trimmed spread's top left: the back cover (the book's summary and details), the spine
  // (`spine` points wide, its title when there is room) and the front cover (the title page),
  // the front on the left in a right-to-left book. Paints the bleed too.
  void paintCoverSpread(cairo_t* cr, const BookPage& title, double spine,
                        const PanelRaster& raster) const;

  // Warnings found so far (missing fonts, words that do not fit their balloon even in the
  // smallest letters), once each, for the command to print.
  std::vector<std::string> warnings() const;

  // While set, the lines of lettering painted are added to `lines` (for a text layer).
  void collectLettering(std::vector<DrawnLine>* lines) { lettering_ = lines; }
  // Whether balloons and captions are drawn with their words (true) or empty, for words laid
  // over the picture as live text; sound effects are drawn either way (and collected only when
  // the words are drawn).
  void drawWords(bool draw) { wordsDrawn_ = draw; }

 private:
  // A warning for the characters of the balloons no installed font can draw.
  void warnMissingGlyphs();
  void paintPanel(cairo_t* cr, const BookPanel& panel, const PanelRaster& raster) const;
  void paintBalloon(cairo_t* cr, const Balloon& balloon) const;
  void paintTitlePage(cairo_t* cr, const BookPage& page, const PanelRaster& raster) const;
  void paintFolio(cairo_t* cr, const BookPage& page) const;
  // The end page that pads a printed book: "The end" and the book's details.
  void paintEndPage(cairo_t* cr) const;
  // The cast: "The cast" over the portraits, each named under it.
  void paintCastPage(cairo_t* cr, const BookPage& page, const PanelRaster& raster) const;
  // What the cover says under its art, as Pango markup: the level of detail for a reader, in
  // the accent colour ("The short telling"), and when the session was played, when known.
  std::string creditsMarkup() const;
  // "Green's story in the Hydroelectric Plant, the short telling. In the courtyard, in the
  // hangar and in the armory."
  std::string summary() const;

  const Book& book_;
  const PublishStyle& style_;
  std::vector<std::string> warnings_;
  mutable std::set<std::string> overfull_;  // the words of balloons they do not fit in
  std::vector<DrawnLine>* lettering_ = nullptr;
  bool wordsDrawn_ = true;
};

// Rasterizes the part of an image that a panel shows at dpi (never above the image's own
// resolution), with paper where the crop reaches past the image; gray when asked. The caller
// owns the result.
cairo_surface_t* rasterizeCrop(cairo_surface_t* image, const BookPanel& panel, double dpi,
                               const Color& paper, bool grayscale);

// The level of detail as the cover tells a reader: "The highlights", "The short telling", "The
// full story", "Every moment"; "A telling of its own" for a threshold given directly.
std::string levelOfDetailTitle(int level);
// The same inside a sentence: "the short telling".
std::string levelOfDetailPhrase(int level);
// The book in a sentence, for a reader: "Green's story in the Hydroelectric Plant, the short
// telling." (the map's id only where the WAD names no level: "in MAP11").
std::string storyWords(const Book& book);

}  // namespace gamecomic::publish
