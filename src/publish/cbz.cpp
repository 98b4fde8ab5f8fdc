// The comic book archive: pages 0001.jpg... stored uncompressed in reading order, and
// ComicInfo.xml (the Anansi v2.0 schema, whose elements are a sequence: order matters).
#include <tinyxml2.h>
#include <zip.h>

#include <cstring>
#include <ctime>
#include <set>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/text.h"
#include "publish/outputs.h"
#include "publish/page_painter.h"

namespace gamecomic::publish {
namespace {

void element(tinyxml2::XMLPrinter& out, const char* name, const std::string& text) {
  if (text.empty()) return;
  out.OpenElement(name);
  out.PushText(text.c_str());
  out.CloseElement(true);
}

void element(tinyxml2::XMLPrinter& out, const char* name, int value) {
  out.OpenElement(name);
  out.PushText(value);
  out.CloseElement(true);
}

std::string joinUnique(const std::vector<std::string>& values) {
  std::string out;
  std::set<std::string> seen;
  for (const auto& value : values) {
    if (value.empty() || !seen.insert(value).second) continue;
    out += (out.empty() ? "" : ", ") + value;
  }
  return out;
}

// What both the ComicInfo.xml and the ComicBookInfo of the ZIP comment say.
struct ComicMetadata {
  std::string who;     // the point of view's name
  std::string title;   // the book's, as its cover and its PDF say it
  std::string series;  // one per session and point of view: "Hydroelectric Plant: Green"
  std::string summary;
  std::vector<std::string> characters;  // names, the point of view first
  std::vector<std::string> locations;   // zone names, as the scenes go
};

ComicMetadata comicMetadata(const Book& book) {
  ComicMetadata meta;
  meta.who = bidiIsolated(book.povName.empty() ? book.pov : book.povName);
  meta.title = book.title.empty() ? std::string("A GameComic") : book.title;
  // The level's name where the WAD gives one, else the map's id ("MAP01: Green").
  const std::string place = !book.levelName.empty() ? bidiIsolated(book.levelName)
                            : !book.map.empty()     ? book.map
                                                    : std::string("GameComic");
  meta.series = place + ": " + meta.who;
  meta.summary = storyWords(book);
  meta.characters.push_back(meta.who);
  for (const auto& page : book.pages) {
    for (const auto& row : page.rows) {
      for (const auto& panel : row.panels) {
        for (const auto& balloon : panel.balloons) {
          if (balloon.speaker == book.pov || balloon.speakerName.empty()) continue;
          meta.characters.push_back(bidiIsolated(balloon.speakerName));
        }
      }
    }
  }
  for (const auto& scene : book.scenes)
    meta.locations.push_back(!scene.zoneName.empty() ? scene.zoneName : scene.title);
  return meta;
}

// ComicBookInfo 1.0 (the JSON that Calibre and ComicRack read from a CBZ's ZIP comment).
std::string comicBookInfo(const Book& book, const PublishStyle& style, const BookDate& date) {
  const ComicMetadata meta = comicMetadata(book);
  std::string tags;
  for (const std::string& tag : {std::string("GameComic"), book.map, book.levelName, style.genre}) {
    if (!tag.empty()) tags += (tags.empty() ? "" : ", ") + jsonQuoted(tag);
  }
  std::string json = "{\"appID\": \"GameComic\", \"lastModified\": " + jsonQuoted(date.iso()) +
                     ", \"ComicBookInfo/1.0\": {";
  json += "\"series\": " + jsonQuoted(meta.series);
  json += ", \"title\": " + jsonQuoted(meta.title);
  if (book.levelOfDetail > 0) json += ", \"issue\": " + std::to_string(book.levelOfDetail);
  json += ", \"publicationYear\": " + std::to_string(date.year);
  json += ", \"publicationMonth\": " + std::to_string(date.month);
  if (!style.publisher.empty()) json += ", \"publisher\": " + jsonQuoted(style.publisher);
  json += ", \"genre\": " + jsonQuoted(style.genre);
  json += ", \"language\": " + jsonQuoted(style.language);
  json += ", \"comments\": " + jsonQuoted(meta.summary);
  // One credit: readers that list the credits' people as authors (Calibre) would name it twice.
  json += ", \"credits\": [{\"person\": \"GameComic\", \"role\": \"Writer\", \"primary\": true}]";
  json += ", \"tags\": [" + tags + "]}}";
  return json;
}

}  // namespace

std::string comicInfoXml(const Book& book, const PublishStyle& style,
                         const std::vector<PageImage>& pages, const BookDate& date) {
  const ComicMetadata meta = comicMetadata(book);

  tinyxml2::XMLPrinter out;
  out.PushHeader(false, true);
  out.OpenElement("ComicInfo");
  out.PushAttribute("xmlns:xsi", "http://www.w3.org/2001/XMLSchema-instance");
  out.PushAttribute("xmlns:xsd", "http://www.w3.org/2001/XMLSchema");
  element(out, "Title", meta.title);
  element(out, "Series", meta.series);
  if (book.levelOfDetail > 0) element(out, "Number", std::to_string(book.levelOfDetail));
  element(out, "Summary", meta.summary);
  element(out, "Year", date.year);
  element(out, "Month", date.month);
  element(out, "Day", date.day);
  element(out, "Writer", "GameComic");
  element(out, "Letterer", "GameComic");
  element(out, "Publisher", style.publisher);
  element(out, "Genre", style.genre);
  element(out, "PageCount", static_cast<int>(pages.size()));
  element(out, "LanguageISO", style.language);
  element(out, "BlackAndWhite", book.geometry.grayscale ? "Yes" : "No");
  element(out, "Manga", book.geometry.rightToLeft ? "YesAndRightToLeft" : "No");
  element(out, "Characters", joinUnique(meta.characters));
  element(out, "Locations", joinUnique(meta.locations));
  element(out, "AgeRating", style.ageRating);
  out.OpenElement("Pages");
  for (size_t i = 0; i < pages.size() && i < book.pages.size(); ++i) {
    const BookPage& page = book.pages[i];
    out.OpenElement("Page");
    out.PushAttribute("Image", static_cast<int>(i));
    if (page.kind == PageKind::kTitle) out.PushAttribute("Type", "FrontCover");
    out.PushAttribute("ImageSize", static_cast<int64_t>(pages[i].bytes.size()));
    if (!page.scenesStarting.empty()) {
      const int scene = page.scenesStarting.front();
      const std::string mark =
          scene < static_cast<int>(book.scenes.size()) && !book.scenes[size_t(scene)].title.empty()
              ? book.scenes[size_t(scene)].title
              : "Scene " + std::to_string(scene + 1);
      out.PushAttribute("Bookmark", mark.c_str());
    }
    out.PushAttribute("ImageWidth", pages[i].width);
    out.PushAttribute("ImageHeight", pages[i].height);
    out.CloseElement();
  }
  out.CloseElement();
  out.CloseElement();
  return std::string(out.CStr(), static_cast<size_t>(out.CStrSize() - 1));
}

void writeCbz(const std::filesystem::path& path, const Book& book, const PublishStyle& style,
              const std::vector<PageImage>& pages, const BookDate& date) {
  const std::string info = comicInfoXml(book, style, pages, date);
  // libzip turns a time into DOS fields with localtime(); mktime of the wanted fields undoes
  // that, so the archive holds the same fields in every time zone.
  std::tm fields{};
  fields.tm_year = date.year - 1900;
  fields.tm_mon = date.month - 1;
  fields.tm_mday = date.day;
  fields.tm_hour = date.hour;
  fields.tm_min = date.minute;
  fields.tm_sec = date.second;
  fields.tm_isdst = -1;
  const std::time_t mtime = std::mktime(&fields);

  AtomicFile file(path);
  int error = 0;
  zip_t* archive = zip_open(file.tempPath().c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
  if (!archive) {
    zip_error_t why;
    zip_error_init_with_code(&why, error);
    const std::string message = zip_error_strerror(&why);
    zip_error_fini(&why);
    throw InputError({path.string(), 0}, "cannot be written (" + message + ")");
  }
  auto add = [&](const std::string& name, const std::string& bytes, bool store) {
    zip_source_t* source = zip_source_buffer(archive, bytes.data(), bytes.size(), 0);
    if (!source) throw std::runtime_error(std::string("libzip: ") + zip_strerror(archive));
    const zip_int64_t index = zip_file_add(archive, name.c_str(), source, ZIP_FL_ENC_UTF_8);
    if (index < 0) {
      zip_source_free(source);
      throw std::runtime_error(std::string("libzip: ") + zip_strerror(archive));
    }
    const auto entry = static_cast<zip_uint64_t>(index);
    zip_set_file_compression(archive, entry, store ? ZIP_CM_STORE : ZIP_CM_DEFLATE, 0);
    zip_file_set_mtime(archive, entry, mtime, 0);
  };
  try {
    for (const auto& page : pages) add(page.name, page.bytes, true);
    add("ComicInfo.xml", info, false);
    const std::string comment = comicBookInfo(book, style, date);
    if (zip_set_archive_comment(archive, comment.data(),
                                static_cast<zip_uint16_t>(comment.size())) != 0)
      throw std::runtime_error(std::string("libzip: ") + zip_strerror(archive));
  } catch (...) {
    zip_discard(archive);
    throw;
  }
  if (zip_close(archive) != 0) {
    // The archive is written at close: a full disk or a lost folder is the user's to fix.
    const int system = zip_error_code_system(zip_get_error(archive));
    const std::string message = zip_error_system_type(zip_get_error(archive)) == ZIP_ET_SYS
                                    ? std::string(std::strerror(system))
                                    : std::string(zip_strerror(archive));
    zip_discard(archive);
    throw InputError({path.string(), 0}, "cannot be written (" + message + ")");
  }
  file.commit();
}

}  // namespace gamecomic::publish
