// Text on Cairo with Pango (see pango_text.h).
#include "publish/pango_text.h"

#include <fmt/format.h>
#include <glib.h>

#include <algorithm>
#include <cmath>

namespace gamecomic::publish {

void setColor(cairo_t* cr, const Color& color) {
  cairo_set_source_rgb(cr, color.r, color.g, color.b);
}

// A layout at 72 dpi (user space is points) with unhinted metrics, so that the PDF, the SVG
// and the PNG break lines in the same places.
LayoutPtr makeLayout(cairo_t* cr, const std::string& text, const std::string& families, double size,
                     bool bold, bool upper) {
  PangoContext* context = pango_cairo_create_context(cr);
  pango_cairo_context_set_resolution(context, 72);
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  pango_cairo_context_set_font_options(context, options);
  cairo_font_options_destroy(options);
  LayoutPtr layout(pango_layout_new(context));
  g_object_unref(context);

  PangoFontDescription* description = pango_font_description_from_string(families.c_str());
  pango_font_description_set_absolute_size(description, size * PANGO_SCALE);
  pango_font_description_set_weight(description, bold ? PANGO_WEIGHT_BOLD : PANGO_WEIGHT_NORMAL);
  pango_layout_set_font_description(layout.get(), description);
  pango_font_description_free(description);

  PangoAttrList* attributes = pango_attr_list_new();
#if PANGO_VERSION_CHECK(1, 50, 0)
  if (upper)
    pango_attr_list_insert(attributes,
                           pango_attr_text_transform_new(PANGO_TEXT_TRANSFORM_UPPERCASE));
  pango_layout_set_text(layout.get(), text.data(), static_cast<int>(text.size()));
#else
  if (upper) {
    gchar* shouted = g_utf8_strup(text.data(), static_cast<gssize>(text.size()));
    pango_layout_set_text(layout.get(), shouted, -1);
    g_free(shouted);
  } else {
    pango_layout_set_text(layout.get(), text.data(), static_cast<int>(text.size()));
  }
#endif
  pango_layout_set_attributes(layout.get(), attributes);
  pango_attr_list_unref(attributes);
  pango_layout_set_wrap(layout.get(), PANGO_WRAP_WORD_CHAR);
  return layout;
}

Extent extentOf(PangoLayout* layout) {
  PangoRectangle logical;
  pango_layout_get_extents(layout, nullptr, &logical);
  return Extent{logical.width / double(PANGO_SCALE), logical.height / double(PANGO_SCALE)};
}

std::string familyList(const LetteringStyle& lettering, const std::string& first) {
  return first + ", " + lettering.fallback;
}

namespace {

bool upperCased(PangoLayout* layout) {
#if PANGO_VERSION_CHECK(1, 50, 0)
  PangoAttrList* attributes = pango_layout_get_attributes(layout);
  if (!attributes) return false;
  bool upper = false;
  PangoAttrIterator* it = pango_attr_list_get_iterator(attributes);
  do {
    const PangoAttribute* transform = pango_attr_iterator_get(it, PANGO_ATTR_TEXT_TRANSFORM);
    if (transform &&
        reinterpret_cast<const PangoAttrInt*>(transform)->value == PANGO_TEXT_TRANSFORM_UPPERCASE)
      upper = true;
  } while (!upper && pango_attr_iterator_next(it));
  pango_attr_iterator_destroy(it);
  return upper;
#else
  (void)layout;
  return false;  // the text itself was upper-cased
#endif
}

std::string number(double value) { return fmt::format("{:.2f}", value); }

}  // namespace

std::string xmlEscaped(const std::string& text) {
  gchar* markup = g_markup_escape_text(text.c_str(), static_cast<gssize>(text.size()));
  std::string out(markup);
  g_free(markup);
  return out;
}

void collectLines(cairo_t* cr, PangoLayout* layout, std::vector<DrawnLine>& lines) {
  double x0 = 0, y0 = 0;
  if (cairo_has_current_point(cr)) cairo_get_current_point(cr, &x0, &y0);
  const PangoFontDescription* font = pango_layout_get_font_description(layout);
  const std::string text = pango_layout_get_text(layout);
  const bool upper = upperCased(layout);
  PangoLayoutIter* it = pango_layout_get_iter(layout);
  do {
    PangoLayoutLine* line = pango_layout_iter_get_line_readonly(it);
    const auto start = static_cast<size_t>(line->start_index);
    const auto length = static_cast<size_t>(line->length);
    if (start >= text.size() || length == 0) continue;
    std::string words = text.substr(start, length);
    while (!words.empty() && (words.back() == ' ' || words.back() == '\n')) words.pop_back();
    if (words.empty()) continue;
    if (upper) {
      gchar* shouted = g_utf8_strup(words.data(), static_cast<gssize>(words.size()));
      words = shouted;
      g_free(shouted);
    }
    PangoRectangle logical;
    pango_layout_iter_get_line_extents(it, nullptr, &logical);
    DrawnLine drawn;
    drawn.text = std::move(words);
    cairo_get_matrix(cr, &drawn.matrix);
    drawn.x = x0 + logical.x / double(PANGO_SCALE);
    drawn.y = y0 + pango_layout_iter_get_baseline(it) / double(PANGO_SCALE);
    drawn.width = logical.width / double(PANGO_SCALE);
    drawn.size = font ? pango_font_description_get_size(font) / double(PANGO_SCALE) : 12;
    drawn.families = font && pango_font_description_get_family(font)
                         ? pango_font_description_get_family(font)
                         : "sans-serif";
    drawn.bold = font && pango_font_description_get_weight(font) >= PANGO_WEIGHT_BOLD;
    lines.push_back(std::move(drawn));
  } while (pango_layout_iter_next_line(it));
  pango_layout_iter_free(it);
}

namespace {

std::string textElements(const std::vector<DrawnLine>& lines) {
  std::string out;
  for (const DrawnLine& line : lines) {
    const cairo_matrix_t& m = line.matrix;
    out += "<text xml:space=\"preserve\" transform=\"matrix(" + number(m.xx) + " " + number(m.yx) +
           " " + number(m.xy) + " " + number(m.yy) + " " + number(m.x0) + " " + number(m.y0) +
           ")\" x=\"" + number(line.x) + "\" y=\"" + number(line.y) + "\" font-family=\"" +
           xmlEscaped(line.families) + "\" font-size=\"" + number(line.size) + "\"" +
           (line.bold ? " font-weight=\"bold\"" : "") + " textLength=\"" + number(line.width) +
           "\" lengthAdjust=\"spacingAndGlyphs\">" + xmlEscaped(line.text) + "</text>\n";
  }
  return out;
}

}  // namespace

std::string svgTextLayer(const std::vector<DrawnLine>& lines) {
  if (lines.empty()) return "";
  return "<g id=\"lettering\" fill=\"#000\" fill-opacity=\"0\">\n" + textElements(lines) + "</g>\n";
}

std::string liveLettering(const std::vector<DrawnLine>& all, const Rect& area, const Color& ink) {
  std::vector<DrawnLine> lines;
  for (const DrawnLine& line : all) {
    double x = line.x, y = line.y;
    cairo_matrix_transform_point(&line.matrix, &x, &y);
    if (x >= area.x && x < area.right() && y >= area.y && y < area.bottom()) lines.push_back(line);
  }
  if (lines.empty()) return "";
  const auto channel = [](double value) {
    return static_cast<int>(std::lround(std::clamp(value, 0.0, 1.0) * 255));
  };
  return fmt::format(
             "<svg class=\"lettering\" viewBox=\"{} {} {} {}\" preserveAspectRatio=\"none\" "
             "fill=\"#{:02x}{:02x}{:02x}\" aria-hidden=\"true\">\n",
             number(area.x), number(area.y), number(area.width), number(area.height),
             channel(ink.r), channel(ink.g), channel(ink.b)) +
         textElements(lines) + "</svg>";
}

}  // namespace gamecomic::publish
