// Measuring balloon text with Pango exactly as the publisher will lay it out: 72 units to
// the inch (one unit is one image pixel here), unhinted metrics, word wrapping, centred lines,
// all capitals by default, the style's family list with fontconfig's fallback for every
// script the first family lacks.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace gamecomic::lettering {

struct TextStyle {
  std::string families = "Comic Neue, DejaVu Sans";  // Pango family list, first wanted
  double size = 33;  // absolute size in image pixels (8 pt at 300 dpi)
  bool bold = true;
  bool upperCase = true;  // PANGO_TEXT_TRANSFORM_UPPERCASE
};

// The logical extents of a laid-out text.
struct TextBlock {
  double width = 0;  // widest line
  double height = 0;
  std::vector<double> lineWidths;  // top to bottom
  int unknownGlyphs = 0;           // glyphs no font had (drawn as boxes)
};

class TextMeasurer {
 public:
  TextMeasurer();
  ~TextMeasurer();
  TextMeasurer(const TextMeasurer&) = delete;
  TextMeasurer& operator=(const TextMeasurer&) = delete;

  // Lays text out wrapped at wrapWidth (<= 0: one line per paragraph).
  TextBlock measure(const std::string& text, const TextStyle& style, double wrapWidth) const;

  // The family fontconfig actually gives for the style's first family; "" when it is that
  // family. Used for a warning naming a missing font, never a silent substitution.
  std::string substituteFor(const TextStyle& style) const;

 private:
  struct Pango;
  std::unique_ptr<Pango> pango_;
};

}  // namespace gamecomic::lettering
