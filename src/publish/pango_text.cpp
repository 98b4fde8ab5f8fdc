// Text on Cairo with Pango (see pango_text.h).
#include "publish/pango_text.h"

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

}  // namespace gamecomic::publish
