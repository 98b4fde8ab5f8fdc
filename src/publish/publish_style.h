// What publishing reads from a style sheet: [panel], [lettering], [title], [pdf], [png],
// [html] and [cbz]. Lengths are points.
#pragma once

#include <string>

#include "core/style_sheet.h"

namespace gamecomic::publish {

struct Color {
  double r = 0, g = 0, b = 0;
};

struct LetteringStyle {
  std::string font = "Comic Neue";       // balloons and captions
  std::string fallback = "DejaVu Sans";  // for scripts the font lacks
  double size = 8;                       // points, when the letterer left it to the style
  double minSize = 5;                    // text is shrunk down to this to fit its balloon
  std::string weight = "bold";           // normal, bold
  bool upperCase = true;                 // comic lettering: all capitals
  double padding = 4;                    // inside the balloon
  double line = 0.9;                     // outline width
  Color ink{0, 0, 0};
  Color balloon{1, 1, 1};
  Color caption{1, 0.94, 0.66};
  std::string soundFont = "Comic Neue";
  Color soundFill{1, 0.82, 0.12};
  Color soundOutline{0, 0, 0};
};

struct PublishStyle {
  std::string name;  // the style sheet's name
  // [panel]
  double border = 1.2;  // panel border width
  Color borderColor{0, 0, 0};
  Color paper{1, 1, 1};
  double printDpi = 300;  // panel images in the PDF are resampled to at most this
  int jpegQuality = 90;   // panel pixels in the PDF and SVG are JPEG at this quality
  LetteringStyle lettering;
  // [title]
  std::string titleFont = "Comic Neue";
  Color titleBackground{0.11, 0.17, 0.33};
  Color titleInk{1, 1, 1};
  Color titleAccent{1, 0.82, 0.12};
  // [pdf]
  std::string author = "GameComic";
  std::string subject = "A comic book of a recorded game session";
  std::string keywords = "comic, game, session";
  std::string pdfStandard = "none";  // none, x4 (PDF/X-4 with a CMYK printer's output intent)
  // [png]
  double pngDpi = 192;  // PNG and CBZ pages; the HTML panels are 1x at half of it, 3x at 1.5 times
  // [html]
  int thumbnailWidth = 240;          // pixels
  std::string language = "en";       // also the CBZ's LanguageISO
  std::string colorScheme = "auto";  // light, dark, auto (follow the reader's system)
  bool strip = false;                // also reader/strip.html: every panel in one column
  // [cbz]
  std::string publisher;  // ComicInfo Publisher, empty for none
  std::string genre = "Action";
  std::string ageRating = "Teen";  // ComicInfo AgeRating, one of the v2.0 schema's words
  int cbzJpegQuality = 90;         // CBZ pages are JPEG at this quality
};

// Reads the publishing sections; InputError for a bad or unknown key.
PublishStyle readPublishStyle(const StyleSheet& sheet);

}  // namespace gamecomic::publish
