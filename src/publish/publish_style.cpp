// Reading the publishing sections of a style sheet.
#include "publish/publish_style.h"

#include "core/text.h"

namespace gamecomic::publish {
namespace {

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

Color readColor(StrictTable& table, const std::string& key, Color fallback) {
  if (!table.has(key)) {
    table.string(key, "");
    return fallback;
  }
  const std::string text = table.string(key, "");
  if (text.size() != 7 || text[0] != '#')
    table.fail(key, "'" + text + "' is not a colour like #1d2b53");
  int values[6];
  for (int i = 0; i < 6; ++i) {
    values[i] = hexDigit(text[static_cast<size_t>(i) + 1]);
    if (values[i] < 0) table.fail(key, "'" + text + "' is not a colour like #1d2b53");
  }
  return Color{(values[0] * 16 + values[1]) / 255.0, (values[2] * 16 + values[3]) / 255.0,
               (values[4] * 16 + values[5]) / 255.0};
}

double readLength(StrictTable& table, const std::string& key, double fallback, double max) {
  if (!table.has(key)) {
    table.string(key, "");
    return fallback;
  }
  const std::string text = table.string(key, "");
  double points = 0;
  if (!parseLength(text, points) || points < 0 || points > max) {
    table.fail(key, "'" + text + "' is not a length such as 8pt or 0.5mm (at most " +
                        std::to_string(static_cast<int>(max)) + "pt)");
  }
  return points;
}

}  // namespace

PublishStyle readPublishStyle(const StyleSheet& sheet) {
  PublishStyle style;
  style.name = sheet.name();

  StrictTable panel = sheet.section("panel");
  style.border = readLength(panel, "border", style.border, 36);
  style.borderColor = readColor(panel, "border-color", style.borderColor);
  style.paper = readColor(panel, "paper", style.paper);
  style.printDpi = panel.number("print-dpi", style.printDpi, {72, 1200});
  style.jpegQuality = static_cast<int>(panel.integer("jpeg-quality", style.jpegQuality, {30, 100}));
  panel.finish();

  StrictTable text = sheet.section("lettering");
  LetteringStyle& l = style.lettering;
  l.font = text.string("font", l.font);
  l.fallback = text.string("fallback", l.fallback);
  l.size = readLength(text, "size", l.size, 72);
  if (l.size <= 0) text.fail("size", "letters of 0pt cannot be read; give a size such as 8pt");
  l.minSize = readLength(text, "min-size", l.minSize, 72);
  if (l.minSize > l.size) {
    text.fail("min-size",
              formatNumber(l.minSize) + "pt is larger than size (" + formatNumber(l.size) + "pt)");
  }
  l.weight = text.choice("weight", l.weight, {"normal", "bold"});
  l.upperCase = text.choice("case", "upper", {"upper", "as-written"}) == "upper";
  l.padding = readLength(text, "padding", l.padding, 72);
  l.line = readLength(text, "line", l.line, 12);
  l.ink = readColor(text, "ink", l.ink);
  l.balloon = readColor(text, "balloon", l.balloon);
  l.caption = readColor(text, "caption", l.caption);
  l.soundFont = text.string("sound-font", l.soundFont);
  l.soundFill = readColor(text, "sound-fill", l.soundFill);
  l.soundOutline = readColor(text, "sound-outline", l.soundOutline);
  text.finish();

  StrictTable title = sheet.section("title");
  style.titleFont = title.string("font", style.titleFont);
  style.titleBackground = readColor(title, "background", style.titleBackground);
  style.titleInk = readColor(title, "ink", style.titleInk);
  style.titleAccent = readColor(title, "accent", style.titleAccent);
  title.finish();

  StrictTable pdf = sheet.section("pdf");
  style.author = pdf.string("author", style.author);
  style.subject = pdf.string("subject", style.subject);
  style.keywords = pdf.string("keywords", style.keywords);
  style.pdfStandard = pdf.choice("standard", style.pdfStandard, {"none", "x4"});
  pdf.finish();

  StrictTable png = sheet.section("png");
  style.pngDpi = png.number("dpi", style.pngDpi, {36, 600});
  png.finish();

  StrictTable html = sheet.section("html");
  style.thumbnailWidth =
      static_cast<int>(html.integer("thumbnail-width", style.thumbnailWidth, {32, 1024}));
  style.language = html.string("language", style.language);
  style.colorScheme = html.choice("color-scheme", style.colorScheme, {"auto", "light", "dark"});
  style.strip = html.boolean("strip", style.strip);
  html.finish();

  StrictTable cbz = sheet.section("cbz");
  style.publisher = cbz.string("publisher", style.publisher);
  style.genre = cbz.string("genre", style.genre);
  style.ageRating = cbz.choice("age-rating", style.ageRating,
                               {"Unknown", "Adults Only 18+", "Early Childhood", "Everyone",
                                "Everyone 10+", "G", "Kids to Adults", "M", "MA15+", "Mature 17+",
                                "PG", "R18+", "Rating Pending", "Teen", "X18+"});
  style.cbzJpegQuality =
      static_cast<int>(cbz.integer("jpeg-quality", style.cbzJpegQuality, {1, 100}));
  cbz.finish();
  return style;
}

}  // namespace gamecomic::publish
