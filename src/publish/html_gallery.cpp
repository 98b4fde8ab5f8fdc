// The HTML gallery: a reader page per book page, a transcript per book and an index of every
// book, from mustache templates. Every text from the log goes through {{...}}, which escapes.
#include <algorithm>
#include <cmath>
#include <kainjow/mustache.hpp>
#include <map>

#include "core/atomic_file.h"
#include "core/text.h"
#include "publish/outputs.h"
#include "publish/page_painter.h"

namespace gamecomic::publish {
namespace {

namespace mustache = kainjow::mustache;

std::string percent(double value) { return formatNumber(std::round(value * 1000) / 1000 + 0.0); }

std::string cssColor(const Color& color) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", static_cast<int>(std::lround(color.r * 255)),
                static_cast<int>(std::lround(color.g * 255)),
                static_cast<int>(std::lround(color.b * 255)));
  return text;
}

std::string render(const std::filesystem::path& templatesDir, const std::string& name,
                   const mustache::data& data) {
  mustache::mustache view(readTemplate(templatesDir, name));
  if (!view.is_valid()) {
    throw InputError(FileLoc{(templatesDir / name).string(), 0}, view.error_message());
  }
  std::string out = view.render(data);
  if (!view.is_valid()) {
    throw InputError(FileLoc{(templatesDir / name).string(), 0}, view.error_message());
  }
  return out;
}

std::string speakerName(const Book& book, const std::string& speaker) {
  if (speaker.empty()) return "Someone";
  if (speaker == book.pov && !book.povName.empty()) return book.povName;
  return speaker;
}

// What a page shows and says, in reading order.
mustache::data transcriptLines(const Book& book, const BookPage& page) {
  mustache::data lines{mustache::data::type::list};
  auto addPanel = [&](const BookPanel& panel) {
    mustache::data line;
    line.set("seen", panel.description.empty() ? "A panel." : panel.description);
    mustache::data said{mustache::data::type::list};
    for (const auto& balloon : panel.balloons) {
      mustache::data words;
      words.set("kind", balloonKindName(balloon.kind));
      if (balloon.kind == BalloonKind::kCaption) {
        words.set("who", "Caption:");
      } else if (balloon.kind == BalloonKind::kSound) {
        words.set("who", "Sound:");
      } else {
        words.set("who", speakerName(book, balloon.speaker) +
                             (balloon.kind == BalloonKind::kThought   ? " thinks:"
                              : balloon.kind == BalloonKind::kWhisper ? " whispers:"
                              : balloon.kind == BalloonKind::kShout   ? " shouts:"
                                                                      : ":"));
      }
      words.set("text", balloon.text);
      said.push_back(words);
    }
    line.set("said", said);
    lines.push_back(line);
  };
  if (page.kind == PageKind::kTitle) {
    mustache::data line;
    line.set("seen",
             "The title page: " + (book.title.empty() ? std::string("A GameComic") : book.title) +
                 ". " + speakerName(book, book.pov) + "'s story" +
                 (book.map.empty() ? "" : " on " + book.map) + ", " +
                 levelOfDetailWords(book.levelOfDetail) + ".");
    line.set("said", mustache::data{mustache::data::type::list});
    lines.push_back(line);
  }
  for (const auto& row : page.rows) {
    for (const auto& panel : row.panels) addPanel(panel);
  }
  return lines;
}

std::string pageName(const BookPage& page) {
  return page.kind == PageKind::kTitle ? "Cover" : "Page " + page.label;
}

void setCommon(mustache::data& data, const Book& book, const PublishStyle& style) {
  data.set("language", style.language);
  data.set("direction", book.geometry.rightToLeft ? "rtl" : "ltr");
  data.set("colorScheme", style.colorScheme);
  data.set("title", book.title.empty() ? "A GameComic" : book.title);
  data.set("assets", "../../assets");
  data.set("index", "../../index.html");
}

}  // namespace

std::string readTemplate(const std::filesystem::path& templatesDir, const std::string& name) {
  return readWholeFile(templatesDir / name);
}

void writeReader(const Book& book, const PanelSet& /*panels*/, const PublishStyle& style,
                 const PublishOptions& options, const std::vector<ReaderPage>& pages,
                 std::vector<std::string>& files) {
  const auto readerDir = options.outDir / options.bookId / "reader";
  const std::string prefix = options.bookId + "/reader/";
  // Levels of detail tell a story with other scenes, but at the same moments: the level switch
  // lands on the page of the other book that shows the moment this page begins with.
  std::string pageTicks;
  int at = 0;
  for (const auto& page : pages) {
    if (page.tick < 0) continue;
    pageTicks += (pageTicks.empty() ? "" : " ") + std::to_string(page.tick) + ":" + page.file;
  }
  std::vector<LevelLink> levels = options.levels;
  std::sort(levels.begin(), levels.end(), [](const LevelLink& a, const LevelLink& b) {
    return a.levelOfDetail < b.levelOfDetail;
  });

  for (size_t i = 0; i < pages.size(); ++i) {
    const ReaderPage& page = pages[i];
    if (page.tick >= 0) at = page.tick;  // a page with no story panel: the moment before it
    mustache::data data;
    setCommon(data, book, style);
    data.set("label", page.page->label);
    data.set("pageName", pageName(*page.page));
    data.set("pageCount", std::to_string(pages.size()));
    data.set("position", std::to_string(i + 1));
    data.set("prev", i > 0 ? pages[i - 1].file : std::string());
    data.set("next", i + 1 < pages.size() ? pages[i + 1].file : std::string());
    data.set("first", pages.front().file);
    data.set("last", pages.back().file);
    data.set("pageTicks", pageTicks);
    data.set("pageWidth", percent(book.geometry.width));
    data.set("pageHeight", percent(book.geometry.height));
    data.set("aspect", percent(book.geometry.width / book.geometry.height));
    data.set("paper", cssColor(style.paper));
    mustache::data panelList{mustache::data::type::list};
    for (const auto& panel : page.panels) {
      mustache::data item;
      item.set("src", panel.src);
      item.set("src1x", panel.src1x);
      item.set("width", std::to_string(panel.width));
      item.set("height", std::to_string(panel.height));
      item.set("left", percent(panel.left));
      item.set("top", percent(panel.top));
      item.set("widthPercent", percent(panel.widthPercent));
      item.set("heightPercent", percent(panel.heightPercent));
      item.set("alt", panel.alt);
      panelList.push_back(item);
    }
    data.set("panels", panelList);
    mustache::data levelList{mustache::data::type::list};
    if (levels.size() > 1) {
      for (const auto& level : levels) {
        mustache::data item;
        item.set("label", level.levelOfDetail > 0 ? "Level " + std::to_string(level.levelOfDetail)
                                                  : level.bookId);
        const bool current = level.bookId == options.bookId;
        item.set("href", current ? page.file
                                 : "../../" + level.bookId +
                                       "/reader/0001.html?tick=" + std::to_string(at));
        item.set("current", current);
        levelList.push_back(item);
      }
    }
    data.set("levels", levelList);
    data.set("lines", transcriptLines(book, *page.page));
    writeFileAtomically(readerDir / page.file,
                        render(options.templatesDir, "reader.mustache", data));
    files.push_back(prefix + page.file);
  }

  mustache::data data;
  setCommon(data, book, style);
  data.set("firstPage", pages.front().file);
  data.set("about", "Everything the book shows and says, page by page, in reading order. " +
                        speakerName(book, book.pov) + "'s story" +
                        (book.map.empty() ? "" : " on " + book.map) + ", " +
                        levelOfDetailWords(book.levelOfDetail) + ".");
  mustache::data pageList{mustache::data::type::list};
  for (const auto& page : pages) {
    mustache::data item;
    item.set("file", page.file);
    item.set("heading", pageName(*page.page));
    mustache::data scenes{mustache::data::type::list};
    for (const int scene : page.page->scenesStarting) {
      std::string title = "Scene " + std::to_string(scene + 1);
      if (scene < static_cast<int>(book.scenes.size()) &&
          !book.scenes[size_t(scene)].title.empty()) {
        title += ": " + book.scenes[size_t(scene)].title;
      }
      scenes.push_back(mustache::data(title));
    }
    item.set("scenes", scenes);
    item.set("lines", transcriptLines(book, *page.page));
    pageList.push_back(item);
  }
  data.set("pages", pageList);
  writeFileAtomically(readerDir / "transcript.html",
                      render(options.templatesDir, "transcript.mustache", data));
  files.push_back(prefix + "transcript.html");
}

void writeGallery(const std::vector<PublishedBook>& books, const PublishStyle& style,
                  const std::filesystem::path& templatesDir, const std::filesystem::path& outDir) {
  std::filesystem::create_directories(outDir / "assets");
  for (const char* asset : {"gallery.css", "reader.js"}) {
    writeFileAtomically(outDir / "assets" / asset, readTemplate(templatesDir, asset));
  }
  // Books by point of view, in the order given, each point of view's levels in order.
  std::vector<std::string> order;
  std::map<std::string, std::vector<const PublishedBook*>> byPov;
  for (const auto& book : books) {
    if (!byPov.count(book.pov)) order.push_back(book.pov);
    byPov[book.pov].push_back(&book);
  }
  mustache::data povs{mustache::data::type::list};
  for (const auto& pov : order) {
    auto& list = byPov[pov];
    std::stable_sort(list.begin(), list.end(), [](const PublishedBook* a, const PublishedBook* b) {
      return a->levelOfDetail < b->levelOfDetail;
    });
    mustache::data section;
    section.set("name", list.front()->povName.empty() ? (pov.empty() ? "Books" : pov)
                                                      : list.front()->povName);
    mustache::data items{mustache::data::type::list};
    for (const PublishedBook* book : list) {
      mustache::data item;
      item.set("title", book->title.empty() ? "A GameComic" : book->title);
      item.set("level", levelOfDetailWords(book->levelOfDetail));
      item.set("pages", std::to_string(book->pageCount));
      item.set("reader", book->reader);
      item.set("transcript", book->transcript);
      item.set("thumbnail", book->thumbnail);
      item.set("thumbnailWidth", std::to_string(book->thumbnailWidth));
      item.set("thumbnailHeight", std::to_string(book->thumbnailHeight));
      item.set("alt", "Cover of " +
                          (book->title.empty() ? std::string("A GameComic") : book->title) + ", " +
                          levelOfDetailWords(book->levelOfDetail));
      if (!book->pdf.empty()) item.set("pdf", book->pdf);
      if (!book->cbz.empty()) item.set("cbz", book->cbz);
      items.push_back(item);
    }
    section.set("books", items);
    povs.push_back(section);
  }
  mustache::data data;
  data.set("language", style.language);
  data.set("colorScheme", style.colorScheme);
  data.set("title", "GameComic: every book");
  data.set("povs", povs);
  writeFileAtomically(outDir / "index.html", render(templatesDir, "index.mustache", data));
}

}  // namespace gamecomic::publish
