// Text on Cairo with Pango, as every page painter draws it: layouts at 72 dpi with unhinted
// metrics (the PDF, the SVG and the PNG break lines in the same places).
#pragma once

#include <cairo.h>
#include <pango/pangocairo.h>

#include <memory>
#include <string>
#include <vector>

#include "artifacts/panel_set.h"
#include "publish/publish_style.h"

namespace gamecomic::publish {

struct LayoutDeleter {
  void operator()(PangoLayout* layout) const { g_object_unref(layout); }
};
using LayoutPtr = std::unique_ptr<PangoLayout, LayoutDeleter>;

void setColor(cairo_t* cr, const Color& color);

// Text as XML character data and attribute values, for markup, SVG and XMP (GLib's escaping).
std::string xmlEscaped(const std::string& text);

// A layout of text in the families at size points, bold or not, upper-cased or not, wrapping
// at word boundaries (and inside a word too long for its line).
LayoutPtr makeLayout(cairo_t* cr, const std::string& text, const std::string& families, double size,
                     bool bold, bool upper);

struct Extent {
  double width = 0;
  double height = 0;
};
Extent extentOf(PangoLayout* layout);

// "Comic Neue, DejaVu Sans": a family and the style's fallback.
std::string familyList(const LetteringStyle& lettering, const std::string& first);

// One line of lettering as it was drawn: its words (as shown, upper-cased where the style
// shouts), where its baseline starts in the user space of `matrix` (user to device), how wide
// it is, and its font.
struct DrawnLine {
  std::string text;
  cairo_matrix_t matrix{};
  double x = 0, y = 0, width = 0;
  double size = 0;  // in user units
  std::string families;
  bool bold = false;
};

// The lines of a layout about to be drawn at the current point, added to lines.
void collectLines(cairo_t* cr, PangoLayout* layout, std::vector<DrawnLine>& lines);

// The lines as SVG <text> elements in their fonts, each exactly over the drawn letters and
// transparent: the page looks the same, and its words can be found, selected and read aloud.
std::string svgTextLayer(const std::vector<DrawnLine>& lines);

// The lines that begin inside `area` (in the lines' device units: a page's picture or a panel's
// part of it) as an inline SVG of that area for a reader: the words in ink, over the picture,
// scaling with it; "" when none does.
std::string liveLettering(const std::vector<DrawnLine>& lines, const Rect& area, const Color& ink);

}  // namespace gamecomic::publish
