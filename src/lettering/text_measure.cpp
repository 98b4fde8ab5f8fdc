// Pango text measurement for balloons.
#include "lettering/text_measure.h"

#include <pango/pangocairo.h>

#include <algorithm>
#include <cctype>

namespace gamecomic::lettering {

struct TextMeasurer::Pango {
  PangoFontMap* fontMap = nullptr;
  PangoContext* context = nullptr;
};

TextMeasurer::TextMeasurer() : pango_(std::make_unique<Pango>()) {
  // A font map of our own: measurers on different threads share nothing.
  pango_->fontMap = pango_cairo_font_map_new();
  pango_->context = pango_font_map_create_context(pango_->fontMap);
  pango_cairo_context_set_resolution(pango_->context, 72);
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  pango_cairo_context_set_font_options(pango_->context, options);
  cairo_font_options_destroy(options);
}

TextMeasurer::~TextMeasurer() {
  g_object_unref(pango_->context);
  g_object_unref(pango_->fontMap);
}

namespace {

PangoFontDescription* describe(const TextStyle& style) {
  PangoFontDescription* description = pango_font_description_from_string(style.families.c_str());
  pango_font_description_set_absolute_size(description, style.size * PANGO_SCALE);
  pango_font_description_set_weight(description,
                                    style.bold ? PANGO_WEIGHT_BOLD : PANGO_WEIGHT_NORMAL);
  return description;
}

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string trim(const std::string& text) {
  const size_t begin = text.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  const size_t end = text.find_last_not_of(" \t");
  return text.substr(begin, end - begin + 1);
}

}  // namespace

TextBlock TextMeasurer::measure(const std::string& text, const TextStyle& style,
                                double wrapWidth) const {
  PangoLayout* layout = pango_layout_new(pango_->context);
  PangoFontDescription* description = describe(style);
  pango_layout_set_font_description(layout, description);
  pango_font_description_free(description);
  PangoAttrList* attributes = pango_attr_list_new();
  if (style.upperCase) {
    pango_attr_list_insert(attributes,
                           pango_attr_text_transform_new(PANGO_TEXT_TRANSFORM_UPPERCASE));
  }
  pango_layout_set_attributes(layout, attributes);
  pango_attr_list_unref(attributes);
  pango_layout_set_text(layout, text.data(), static_cast<int>(text.size()));
  pango_layout_set_wrap(layout, PANGO_WRAP_WORD_CHAR);
  pango_layout_set_alignment(layout, PANGO_ALIGN_CENTER);
  pango_layout_set_width(layout, wrapWidth > 0 ? static_cast<int>(wrapWidth * PANGO_SCALE) : -1);

  TextBlock block;
  PangoRectangle logical;
  pango_layout_get_extents(layout, nullptr, &logical);
  block.width = logical.width / static_cast<double>(PANGO_SCALE);
  block.height = logical.height / static_cast<double>(PANGO_SCALE);
  block.unknownGlyphs = pango_layout_get_unknown_glyphs_count(layout);
  PangoLayoutIter* iter = pango_layout_get_iter(layout);
  double widest = 0;
  do {
    PangoRectangle line;
    pango_layout_iter_get_line_extents(iter, nullptr, &line);
    const double width = line.width / static_cast<double>(PANGO_SCALE);
    block.lineWidths.push_back(width);
    widest = std::max(widest, width);
  } while (pango_layout_iter_next_line(iter));
  pango_layout_iter_free(iter);
  g_object_unref(layout);
  // With wrapping on, the layout's logical width is the wrap width; the ink is the lines.
  block.width = widest;
  return block;
}

std::string TextMeasurer::substituteFor(const TextStyle& style) const {
  std::string wanted = style.families;
  const size_t comma = wanted.find(',');
  if (comma != std::string::npos) wanted = wanted.substr(0, comma);
  wanted = trim(wanted);
  PangoFontDescription* description = pango_font_description_from_string(wanted.c_str());
  pango_font_description_set_absolute_size(description, style.size * PANGO_SCALE);
  PangoFont* font = pango_context_load_font(pango_->context, description);
  pango_font_description_free(description);
  if (font == nullptr) return "no font at all";
  PangoFontDescription* loaded = pango_font_describe(font);
  const char* family = pango_font_description_get_family(loaded);
  std::string got = family ? family : "";
  pango_font_description_free(loaded);
  g_object_unref(font);
  return lower(got) == lower(wanted) ? "" : got;
}

}  // namespace gamecomic::lettering
