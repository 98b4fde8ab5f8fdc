// Inside the publishing stage: the writers that the page loop in publish.cpp feeds.
#pragma once

#include <cairo.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "artifacts/book.h"
#include "artifacts/panel_set.h"
#include "publish/publish.h"
#include "publish/publish_style.h"

namespace gamecomic::publish {

// The date written into a book's outputs.
struct BookDate {
  int year = 1980, month = 1, day = 1, hour = 0, minute = 0, second = 0;
  std::string iso() const;  // "1980-01-01T00:00:00"
  std::string pdf() const;  // "D:19800101000000Z"
};
BookDate bookDate(const Book& book, const std::optional<int64_t>& sourceDateEpoch);

// The document information Cairo writes: title, author, subject, keywords (the style's,
// then `keywords`), creator and dates.
void setPdfMetadata(cairo_surface_t* pdf, const Book& book, const PublishStyle& style,
                    const std::vector<std::string>& keywords, const BookDate& date);

// The colour profiles a PDF's output intent names: rgb (sRGB) says what Cairo's colours mean;
// printer, when not empty, is the print shop's CMYK profile and makes the PDF a PDF/X-4.
struct PdfColours {
  std::string rgb;
  std::string printer;
};
// The CMYK printer profile PDF/X-4 names (Ghostscript's SWOP profile, US web coated paper, as
// a US comic is printed); InputError naming the style when it is not installed.
inline constexpr const char* kPrinterProfilePath =
    "/usr/share/color/icc/ghostscript/default_cmyk.icc";
inline constexpr const char* kPrinterCondition = "CGATS TR 001";
inline constexpr const char* kPrinterConditionInfo = "U.S. Web Coated (SWOP)";
std::string printerProfile(const std::string& styleName);

// Cairo's PDF of the book's pages at the indices `pages` (in order), finished with qpdf:
// TrimBox and BleedBox on every page, page labels, the reading direction, the dates in the D:
// form, an output intent (none when colours.rgb is empty; PDF/X-4 with colours.printer), and
// a deterministic /ID. Returns the new file's bytes.
std::string finishPdf(const std::string& cairoPdf, const Book& book, const BookDate& date,
                      const PdfColours& colours, const std::vector<size_t>& pages);
// The same for the cover spread of a book printed with its cover apart (one page: back
// cover, spine `spine` points wide, front cover, with bleed all round).
std::string finishCoverPdf(const std::string& cairoPdf, const Book& book, double spine,
                           const BookDate& date, const PdfColours& colours);

// One page as the CBZ and the HTML reader see it.
struct PageImage {
  std::string name;   // "0001.jpg"
  std::string bytes;  // the encoded picture
  int width = 0;
  int height = 0;
};

void writeCbz(const std::filesystem::path& path, const Book& book, const PublishStyle& style,
              const std::vector<PageImage>& pages, const BookDate& date);
std::string comicInfoXml(const Book& book, const PublishStyle& style,
                         const std::vector<PageImage>& pages, const BookDate& date);

// A panel of the HTML reader: an image of its own, placed over the page in percent.
struct ReaderPanel {
  std::string src;  // 2x, relative to the reader page
  std::string src1x;
  std::string src3x;  // for phones' screens, and for the guided view, which enlarges a panel
  int width = 0;      // 1x pixels
  int height = 0;
  double left = 0, top = 0, widthPercent = 0, heightPercent = 0;
  std::string alt;
  std::string id;         // the panel's id ("s01-f003"), "cover" for the cover
  int tick = -1;          // the moment it shows; -1 for the cover
  int scene = -1;         // the scene it belongs to; -1 for the cover
  Rect pixels;            // where it is in the page's picture, pixels
  std::string lettering;  // its words over it, an inline SVG of the panel (for the strip)
};

struct ReaderPage {
  const BookPage* page = nullptr;
  std::string file;                 // "0001.html"
  std::vector<ReaderPanel> panels;  // the cover is one panel of the whole page
  int tick = -1;  // the first moment the page shows, for the level switch; -1: no story panel
  std::string lettering;  // the words of its balloons and captions, an inline SVG over the page
};

// The reader pages, the transcript and the book's thumbnail reference; appends to files.
void writeReader(const Book& book, const PanelSet& panels, const PublishStyle& style,
                 const PublishOptions& options, const std::vector<ReaderPage>& pages,
                 std::vector<std::string>& files);

// The lettering's font files (the style's fonts for balloons and sound effects, regular and
// bold, each with its licence) in assetsDir/fonts, and assetsDir/fonts.css naming them; a font
// whose licence is not found beside its package is not shipped (the reader then uses the
// installed one, or the browser's fallback).
void shipFonts(const LetteringStyle& lettering, const std::filesystem::path& assetsDir);

// Reads a template file; InputError naming it when it is missing.
// Who says a balloon, in words for a reader: its speaker's name, the point of view's name for
// its own lines, "Someone" otherwise (an id is no name to read out).
std::string speakerName(const Book& book, const std::string& speaker, const std::string& name = "");

std::string readTemplate(const std::filesystem::path& templatesDir, const std::string& name);

}  // namespace gamecomic::publish
