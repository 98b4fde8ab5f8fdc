// The publishing stage: a laid-out book into PDF, SVG pages, PNG pages, an HTML reader and a
// CBZ archive, all drawn by one page painter so every format shows the same pages.
//
//   PublishedBook done = publish::publishBook(book, panels, panelsDir, style, options);
//   publish::writeGallery({done}, style, templatesDir, outDir);
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "artifacts/book.h"
#include "artifacts/books_record.h"
#include "artifacts/panel_set.h"
#include "publish/publish_style.h"

namespace gamecomic::publish {

// Another book of the same point of view, for the reader's level-of-detail switch.
struct LevelLink {
  std::string bookId;
  int levelOfDetail = 0;
};

struct PublishOptions {
  std::vector<std::string> formats = {"pdf", "svg", "png", "html", "cbz"};
  std::filesystem::path outDir;        // the gallery's root; the book goes to outDir/bookId
  std::string bookId;                  // a folder name: letters, digits, '-', '_'
  std::string bookFile = "book.xml";   // the book.xml laid out, for messages about it
  std::filesystem::path templatesDir;  // templates/html
  // Dates written into the outputs: SOURCE_DATE_EPOCH when set, else the book's date, else
  // 1980-01-01 (the earliest a ZIP archive can say). Never the clock.
  std::optional<int64_t> sourceDateEpoch;
  std::vector<LevelLink> levels;  // every level of this point of view, this one included
  // What the PDF's keywords add to the style sheet's: the session's map, WAD and players.
  // Empty: the book's map and point of view.
  std::vector<std::string> keywords;
  // The ICC profile the PDF's output intent carries (sRGB); empty: no output intent.
  std::string outputProfile;
  bool showProgress = true;  // a progress bar of the pages on a terminal
};

// The sRGB profile of Debian's icc-profiles-free, for PublishOptions::outputProfile; empty
// (and a warning in `warning`) when it is not installed.
std::string srgbProfile(std::string& warning);

// What the gallery's index needs to know of a published book.
struct PublishedBook {
  std::string id;
  std::string title;
  std::string pov;
  std::string povName;
  int levelOfDetail = 0;
  int pageCount = 0;
  std::vector<std::string> files;  // written, relative to outDir, in a fixed order
  // For the gallery, relative to outDir; empty when that format was not made.
  std::string reader;  // the first reader page
  std::string transcript;
  std::string thumbnail;
  int thumbnailWidth = 0;
  int thumbnailHeight = 0;
  std::string pdf;
  std::string coverPdf;  // the cover spread of a book whose cover is printed apart
  std::string cbz;
  std::vector<std::string> warnings;  // missing fonts and the like
};

// The formats publishBook knows.
const std::vector<std::string>& formatNames();
// Returns the formats asked for; throws UsageError naming the first one publishBook does not know.
std::vector<std::string> checkedFormats(const std::vector<std::string>& asked);

// Throws InputError for a panel image that cannot be read or does not match panels.xml.
PublishedBook publishBook(const Book& book, const PanelSet& panels,
                          const std::filesystem::path& panelsDir, const PublishStyle& style,
                          const PublishOptions& options);

// outDir/index.html (every book, with thumbnails) and the shared assets. REQUIRES: the books
// were published with HTML into outDir.
void writeGallery(const std::vector<PublishedBook>& books, const PublishStyle& style,
                  const std::filesystem::path& templatesDir, const std::filesystem::path& outDir);

// One session's books in a library of many (gamecomic gallery).
struct LibrarySession {
  std::string folder;       // relative to the library's root: the session's books and gallery
  BooksRecord record;       // what `book` wrote in folder/books.xml
  bool hasGallery = false;  // folder/index.html was written
};

// outDir/index.html: every session, newest first (those without a date last, then by folder),
// with its map, players and levels and the cover of each point of view's first book, linking to
// the session's own gallery and to each book's reader. The page carries its own style: it needs
// no file beside it.
void writeLibraryPage(const std::vector<LibrarySession>& sessions,
                      const std::filesystem::path& templatesDir,
                      const std::filesystem::path& outDir);

// How many times its image's own pixels a placed panel needs to be drawn at dpi: above 1 it is
// placed larger than its image, and a print of the picture serves it (artifacts/panel_set.h).
double placedScale(const BookPanel& panel, double dpi);

// A folder name for a book: "green-lod2", from its point of view's id made safe (fileNameFor).
std::string bookIdFor(const Book& book);

// Where the shipped styles/, templates/ and samples/ are: $GAMECOMIC_DATA_DIR, else found from
// the program's own place (share/gamecomic of its installed prefix, or of its build tree).
// Throws UsageError when they are in neither.
std::filesystem::path dataDir();

// SOURCE_DATE_EPOCH, the date reproducible builds write into their outputs; nullopt when unset.
// Throws UsageError when it is not a count of seconds.
std::optional<int64_t> sourceDateEpoch();

}  // namespace gamecomic::publish
