#include "artifacts/books_record.h"

#include <tinyxml2.h>

#include "core/atomic_file.h"
#include "core/text.h"
#include "core/xml_fields.h"

namespace gamecomic {

namespace {

constexpr const char* kFormatName = "gamecomic-books";

void pushIfSet(tinyxml2::XMLPrinter& printer, const char* name, const std::string& value) {
  if (!value.empty()) printer.PushAttribute(name, value.c_str());
}

// A file a gallery links to: relative, inside the folder, no "..", no scheme ("javascript:"),
// however its characters are percent-encoded.
std::string linkedFile(XmlFields& fields, const char* name) {
  const std::string value = fields.text(name);
  if (value.empty()) return value;
  const std::string decoded = percentDecoded(value);
  const std::filesystem::path path(decoded);
  bool climbs = false;
  for (const auto& part : path) climbs = climbs || part == "..";
  const bool scheme = decoded.find(':') < decoded.find('/');
  if (path.is_absolute() || climbs || scheme || decoded.find('\\') != std::string::npos) {
    fields.fail(std::string(name) + " '" + value +
                "' is not a path inside the folder of books.xml");
  }
  return value;
}

}  // namespace

std::string formatBooksRecord(const BooksRecord& record) {
  tinyxml2::XMLPrinter printer;
  printer.PushHeader(false, true);
  printer.OpenElement("books");
  printer.PushAttribute("format", kFormatName);
  printer.PushAttribute("version", kBooksFormatVersion);
  printer.PushAttribute("log", record.log.c_str());
  printer.PushAttribute("wad", record.wad.c_str());
  printer.PushAttribute("map", record.map.c_str());
  printer.PushAttribute("seconds", formatNumber(record.seconds).c_str());
  pushIfSet(printer, "date", record.date);
  for (const auto& player : record.players) {
    printer.OpenElement("player");
    printer.PushAttribute("id", player.id.c_str());
    printer.PushAttribute("name", player.name.c_str());
    printer.CloseElement();
  }
  for (const auto& book : record.books) {
    printer.OpenElement("book");
    printer.PushAttribute("id", book.id.c_str());
    printer.PushAttribute("title", book.title.c_str());
    printer.PushAttribute("pov", book.pov.c_str());
    printer.PushAttribute("pov-name", book.povName.c_str());
    printer.PushAttribute("lod", book.levelOfDetail);
    printer.PushAttribute("pages", book.pages);
    pushIfSet(printer, "reader", book.reader);
    if (!book.thumbnail.empty()) {
      printer.PushAttribute("thumbnail", book.thumbnail.c_str());
      printer.PushAttribute("thumbnail-width", book.thumbnailWidth);
      printer.PushAttribute("thumbnail-height", book.thumbnailHeight);
    }
    pushIfSet(printer, "pdf", book.pdf);
    pushIfSet(printer, "cover-pdf", book.coverPdf);
    pushIfSet(printer, "cbz", book.cbz);
    printer.CloseElement();
  }
  printer.CloseElement();
  return printer.CStr();
}

void writeBooksRecord(const BooksRecord& record, const std::filesystem::path& path) {
  writeFileAtomically(path, formatBooksRecord(record));
}

BooksRecord parseBooksRecord(const std::string& text, const std::string& name) {
  tinyxml2::XMLDocument document(true, tinyxml2::PRESERVE_WHITESPACE);
  const tinyxml2::XMLElement& root = parseXmlDocument(document, text, name, XmlText::kRefused);
  XmlFields fields(root, name);
  if (std::string(root.Name()) != "books")
    fields.fail("the root element is <" + std::string(root.Name()) + ">, not <books>");
  if (fields.required("format") != kFormatName)
    fields.fail("format is not \"" + std::string(kFormatName) + "\"");
  if (fields.requiredInteger("version", 1, 1000) != kBooksFormatVersion) {
    fields.fail("version " + std::to_string(kBooksFormatVersion) +
                " is the only one this program reads");
  }
  BooksRecord record;
  record.source = name;
  record.log = fields.required("log");
  record.wad = fields.text("wad");
  record.map = fields.text("map");
  record.seconds = fields.number("seconds", 0, 0, 1e9);
  record.date = fields.text("date");
  if (!record.date.empty() && !isIsoDate(record.date))
    fields.fail("date '" + record.date + "' is not YYYY-MM-DD or YYYY-MM-DDThh:mm:ss");
  fields.finish();
  rejectUnknownChildren(root, name, {"player", "book"});
  for (const tinyxml2::XMLElement* element = root.FirstChildElement("player"); element;
       element = element->NextSiblingElement("player")) {
    XmlFields player(*element, name);
    record.players.push_back({player.required("id"), player.text("name")});
    player.finish();
  }
  for (const tinyxml2::XMLElement* element = root.FirstChildElement("book"); element;
       element = element->NextSiblingElement("book")) {
    XmlFields book(*element, name);
    BooksRecord::Made made;
    made.id = book.required("id");
    if (fileNameFor(made.id) != made.id) book.fail("id '" + made.id + "' is not a folder name");
    made.title = book.text("title");
    made.pov = book.text("pov");
    made.povName = book.text("pov-name");
    made.levelOfDetail = static_cast<int>(book.requiredInteger("lod", 1, 4));
    made.pages = static_cast<int>(book.integer("pages", 0, 0, 100000));
    made.reader = linkedFile(book, "reader");
    made.thumbnail = linkedFile(book, "thumbnail");
    made.thumbnailWidth = static_cast<int>(book.integer("thumbnail-width", 0, 0, 100000));
    made.thumbnailHeight = static_cast<int>(book.integer("thumbnail-height", 0, 0, 100000));
    made.pdf = linkedFile(book, "pdf");
    made.coverPdf = linkedFile(book, "cover-pdf");
    made.cbz = linkedFile(book, "cbz");
    book.finish();
    record.books.push_back(std::move(made));
  }
  return record;
}

BooksRecord readBooksRecord(const std::filesystem::path& path) {
  return parseBooksRecord(readWholeFile(path), path.string());
}

}  // namespace gamecomic
