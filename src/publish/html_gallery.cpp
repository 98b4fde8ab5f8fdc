// The HTML gallery: a reader page per book page, a transcript per book and an index of every
// book, from mustache templates. Every text from the log goes through {{...}}, which escapes.
#include <algorithm>
#include <cmath>
#include <kainjow/mustache.hpp>
#include <map>
#include <set>

#include "core/atomic_file.h"
#include "core/text.h"
#include "publish/outputs.h"
#include "publish/page_painter.h"

namespace gamecomic::publish {
namespace {

namespace mustache = kainjow::mustache;

std::string percent(double value) { return formatNumber(std::round(value * 1000) / 1000 + 0.0); }

std::string renderTemplate(const std::filesystem::path& templatesDir, const std::string& name,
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

// Books by point of view, in the order the points of view first come, each one's books by level.
template <class Made>
std::vector<std::vector<const Made*>> booksByPov(const std::vector<Made>& books) {
  std::vector<std::vector<const Made*>> groups;
  for (const Made& book : books) {
    auto group = std::find_if(groups.begin(), groups.end(),
                              [&](const auto& g) { return g.front()->pov == book.pov; });
    if (group == groups.end()) group = groups.insert(groups.end(), std::vector<const Made*>{});
    group->push_back(&book);
  }
  for (auto& group : groups) {
    std::stable_sort(group.begin(), group.end(), [](const Made* a, const Made* b) {
      return a->levelOfDetail < b->levelOfDetail;
    });
  }
  return groups;
}

std::string cssColor(const Color& color) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", static_cast<int>(std::lround(color.r * 255)),
                static_cast<int>(std::lround(color.g * 255)),
                static_cast<int>(std::lround(color.b * 255)));
  return text;
}

// A line lettered over several panels, said whole where it starts: the whole words of each
// balloon that continues, and the balloons that only go on with one.
struct JoinedLines {
  std::map<const Balloon*, std::string> whole;
  std::set<const Balloon*> goingOn;
};

JoinedLines joinedLines(const Book& book) {
  JoinedLines joined;
  std::map<std::pair<std::string, BalloonKind>, const Balloon*> open;  // by speaker and kind
  for (const BookPage& page : book.pages) {
    for (const BookRow& row : page.rows) {
      for (const BookPanel& panel : row.panels) {
        for (const Balloon& balloon : panel.balloons) {
          const auto key = std::make_pair(balloon.speaker, balloon.kind);
          const auto started = open.find(key);
          if (started != open.end()) {
            joined.whole[started->second] += " " + balloon.text;
            joined.goingOn.insert(&balloon);
            if (!balloon.continues) open.erase(started);
          } else if (balloon.continues) {
            joined.whole[&balloon] = balloon.text;
            open[key] = &balloon;
          }
        }
      }
    }
  }
  return joined;
}

// What a page shows and says, in reading order.
mustache::data transcriptLines(const Book& book, const BookPage& page, const JoinedLines& joined) {
  mustache::data lines{mustache::data::type::list};
  auto addPanel = [&](const BookPanel& panel) {
    mustache::data line;
    line.set("seen", panel.description.empty() ? "A panel." : panel.description);
    mustache::data said{mustache::data::type::list};
    for (const auto& balloon : panel.balloons) {
      if (joined.goingOn.count(&balloon)) continue;
      mustache::data words;
      words.set("kind", balloonKindName(balloon.kind));
      if (balloon.kind == BalloonKind::kCaption) {
        words.set("who", "Caption:");
      } else if (balloon.kind == BalloonKind::kSound) {
        words.set("who", "Sound:");
      } else {
        words.set("who", speakerName(book, balloon.speaker, balloon.speakerName) +
                             (balloon.kind == BalloonKind::kThought   ? " thinks:"
                              : balloon.kind == BalloonKind::kWhisper ? " whispers:"
                              : balloon.kind == BalloonKind::kShout   ? " shouts:"
                                                                      : ":"));
      }
      const auto whole = joined.whole.find(&balloon);
      words.set("text", whole == joined.whole.end() ? balloon.text : whole->second);
      said.push_back(words);
    }
    line.set("said", said);
    lines.push_back(line);
  };
  if (page.kind == PageKind::kTitle) {
    mustache::data line;
    line.set("seen",
             "The title page: " + (book.title.empty() ? std::string("A GameComic") : book.title) +
                 ". " + storyWords(book));
    line.set("said", mustache::data{mustache::data::type::list});
    lines.push_back(line);
  }
  if (page.kind == PageKind::kCast) {
    std::vector<std::string> names;
    for (const BookPanel& portrait : page.art) names.push_back(portrait.description);
    mustache::data line;
    line.set("seen", "The cast: " + join(names, ", ") + ".");
    line.set("said", mustache::data{mustache::data::type::list});
    lines.push_back(line);
  }
  for (const auto& row : page.rows) {
    for (const auto& panel : row.panels) addPanel(panel);
  }
  return lines;
}

std::string pageName(const BookPage& page) {
  switch (page.kind) {
    case PageKind::kTitle:
      return "Cover";
    case PageKind::kCast:
      return "The cast";
    case PageKind::kEnd:
      return "The end";
    default:
      return "Page " + page.label;
  }
}

void setCommon(mustache::data& data, const Book& book, const PublishStyle& style) {
  data.set("language", style.language);
  data.set("direction", book.geometry.rightToLeft ? "rtl" : "ltr");
  data.set("colorScheme", style.colorScheme);
  data.set("title", book.title.empty() ? "A GameComic" : book.title);
  data.set("assets", "../../assets");
  data.set("index", "../../index.html");
}

// reader/strip.html: every panel of the book in one column at the screen's width (48rem at
// most), in reading order, each with its words as live text, a wider gap where a scene begins.
void writeStrip(const Book& book, const PublishStyle& style, const PublishOptions& options,
                const std::vector<ReaderPage>& pages, std::vector<std::string>& files) {
  mustache::data data;
  setCommon(data, book, style);
  data.set("firstPage", pages.front().file);
  mustache::data panelList{mustache::data::type::list};
  int scene = -1;
  for (const ReaderPage& page : pages) {
    for (const ReaderPanel& panel : page.panels) {
      mustache::data item;
      item.set("id", panel.id);
      item.set("src", panel.src);
      item.set("src1x", panel.src1x);
      item.set("src3x", panel.src3x);
      item.set("width", std::to_string(panel.width));
      // The pictures by their widths: at the strip's width the browser takes the smallest that
      // has a pixel for each of the screen's, not the one its pixel ratio names.
      item.set("width2x", std::to_string(2 * panel.width));
      item.set("width3x", std::to_string(3 * panel.width));
      item.set("height", std::to_string(panel.height));
      item.set("pixelWidth", percent(panel.pixels.width));
      item.set("pixelHeight", percent(panel.pixels.height));
      item.set("alt", panel.alt);
      item.set("lettering", panel.lettering);
      item.set("sceneStart", panel.scene != scene && scene != -1);
      if (panel.scene >= 0) scene = panel.scene;
      panelList.push_back(item);
    }
  }
  data.set("panels", panelList);
  const auto file = options.outDir / options.bookId / "reader" / "strip.html";
  writeFileAtomically(file, renderTemplate(options.templatesDir, "strip.mustache", data));
  files.push_back(options.bookId + "/reader/strip.html");
}

}  // namespace

std::string speakerName(const Book& book, const std::string& speaker, const std::string& name) {
  if (!name.empty()) return bidiIsolated(name);
  if (!speaker.empty() && speaker == book.pov)
    return bidiIsolated(book.povName.empty() ? book.pov : book.povName);
  return "Someone";  // another's id is no name to read out
}

std::string readTemplate(const std::filesystem::path& templatesDir, const std::string& name) {
  return readWholeFile(templatesDir / name);
}

void writeReader(const Book& book, const PanelSet& /*panels*/, const PublishStyle& style,
                 const PublishOptions& options, const std::vector<ReaderPage>& pages,
                 std::vector<std::string>& files) {
  const auto readerDir = options.outDir / options.bookId / "reader";
  const std::string prefix = options.bookId + "/reader/";
  const JoinedLines joined = joinedLines(book);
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
    // No link where there is no page to go to (a false section, not an empty href).
    data.set("prevFile", i > 0 ? pages[i - 1].file : std::string());
    data.set("nextFile", i + 1 < pages.size() ? pages[i + 1].file : std::string());
    if (i > 0) {
      data.set("prev", pages[i - 1].file);
    } else {
      data.set("prev", false);
    }
    if (i + 1 < pages.size()) {
      data.set("next", pages[i + 1].file);
    } else {
      data.set("next", false);
    }
    data.set("first", pages.front().file);
    data.set("last", pages.back().file);
    data.set("pageTicks", pageTicks);
    data.set("pageWidth", percent(book.geometry.width));
    data.set("pageHeight", percent(book.geometry.height));
    data.set("aspect", percent(book.geometry.width / book.geometry.height));
    // The page is at least as wide as makes the lettering's letters 11.5 CSS px (a balloon's
    // line 13 px high), and at least 36rem; taller than the window, it scrolls.
    data.set("minWidth", percent(std::max(36.0, book.geometry.width * 11.5 /
                                                    std::max(style.lettering.size, 1.0) / 16)));
    data.set("paper", cssColor(style.paper));
    mustache::data panelList{mustache::data::type::list};
    for (const auto& panel : page.panels) {
      mustache::data item;
      item.set("src", panel.src);
      item.set("src1x", panel.src1x);
      item.set("src3x", panel.src3x);
      item.set("width", std::to_string(panel.width));
      item.set("height", std::to_string(panel.height));
      item.set("left", percent(panel.left));
      item.set("top", percent(panel.top));
      item.set("widthPercent", percent(panel.widthPercent));
      item.set("heightPercent", percent(panel.heightPercent));
      item.set("alt", panel.alt);
      item.set("id", panel.id);
      item.set("tick", panel.tick >= 0 ? std::to_string(panel.tick) : std::string());
      panelList.push_back(item);
    }
    data.set("panels", panelList);
    data.set("lettering", page.lettering);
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
    data.set("lines", transcriptLines(book, *page.page, joined));
    data.set("strip", style.strip);
    writeFileAtomically(readerDir / page.file,
                        renderTemplate(options.templatesDir, "reader.mustache", data));
    files.push_back(prefix + page.file);
  }

  if (style.strip) writeStrip(book, style, options, pages, files);

  mustache::data data;
  setCommon(data, book, style);
  data.set("firstPage", pages.front().file);
  data.set("about", "Everything the book shows and says, page by page, in reading order. " +
                        storyWords(book));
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
    item.set("lines", transcriptLines(book, *page.page, joined));
    pageList.push_back(item);
  }
  data.set("pages", pageList);
  writeFileAtomically(readerDir / "transcript.html",
                      renderTemplate(options.templatesDir, "transcript.mustache", data));
  files.push_back(prefix + "transcript.html");
}

void writeGallery(const std::vector<PublishedBook>& books, const PublishStyle& style,
                  const std::filesystem::path& templatesDir, const std::filesystem::path& outDir) {
  std::filesystem::create_directories(outDir / "assets");
  for (const char* asset : {"gallery.css", "reader.js"}) {
    writeFileAtomically(outDir / "assets" / asset, readTemplate(templatesDir, asset));
  }
  shipFonts(style.lettering, outDir / "assets");
  mustache::data povs{mustache::data::type::list};
  for (const auto& list : booksByPov(books)) {
    const std::string& pov = list.front()->pov;
    mustache::data section;
    section.set("name", list.front()->povName.empty() ? (pov.empty() ? "Books" : pov)
                                                      : list.front()->povName);
    mustache::data items{mustache::data::type::list};
    for (const PublishedBook* book : list) {
      mustache::data item;
      item.set("title", book->title.empty() ? "A GameComic" : book->title);
      // Every level of a point of view has the same title: its words tell them apart.
      item.set("level", levelOfDetailTitle(book->levelOfDetail) +
                            (book->levelOfDetail > 0
                                 ? " (level " + std::to_string(book->levelOfDetail) + " of 4)"
                                 : ""));
      item.set("pages", std::to_string(book->pageCount));
      item.set("reader", book->reader);
      item.set("transcript", book->transcript);
      item.set("thumbnail", book->thumbnail);
      item.set("thumbnailWidth", std::to_string(book->thumbnailWidth));
      item.set("thumbnailHeight", std::to_string(book->thumbnailHeight));
      item.set("alt", "Cover of " +
                          (book->title.empty() ? std::string("A GameComic") : book->title) + ", " +
                          levelOfDetailPhrase(book->levelOfDetail));
      if (!book->pdf.empty()) item.set("pdf", book->pdf);
      if (!book->coverPdf.empty()) item.set("coverPdf", book->coverPdf);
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
  writeFileAtomically(outDir / "index.html", renderTemplate(templatesDir, "index.mustache", data));
}

namespace {

// "2 min 40 s", "45 s"
std::string durationWords(double seconds) {
  const long total = std::lround(seconds);
  if (total < 60) return std::to_string(total) + " s";
  const long minutes = total / 60, rest = total % 60;
  return std::to_string(minutes) + " min" + (rest ? " " + std::to_string(rest) + " s" : "");
}

// A link to a file of a session's folder: a relative path, percent-encoded, so that no folder
// name ("javascript:…") reads as a scheme.
std::string linkIn(const std::string& folder, const std::string& file) {
  return file.empty() ? file : urlPath(folder + "/" + file);
}

mustache::data sessionData(const LibrarySession& session) {
  const BooksRecord& record = session.record;
  mustache::data data;
  data.set("folder", session.folder);
  data.set("date", record.date.empty() ? "date unknown" : record.date.substr(0, 10));
  data.set("map", record.map.empty() ? "an unknown map" : record.map);
  data.set("wad", record.wad);
  data.set("length", durationWords(record.seconds));
  std::vector<std::string> names;
  for (const auto& player : record.players)
    names.push_back(player.name.empty() ? player.id : player.name);
  data.set("players", names.empty() ? "no players" : join(names, ", "));
  std::vector<int> levels;
  for (const auto& book : record.books) levels.push_back(book.levelOfDetail);
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  std::vector<std::string> levelNames;
  for (const int level : levels) levelNames.push_back(std::to_string(level));
  data.set("levels", (levels.size() == 1 ? "level " : "levels ") + join(levelNames, ", "));
  data.set("bookCount",
           std::to_string(record.books.size()) + (record.books.size() == 1 ? " book" : " books"));
  if (session.hasGallery) data.set("gallery", linkIn(session.folder, "index.html"));
  // Each point of view: the cover of its first level, and a link to every level's reader.
  mustache::data povs{mustache::data::type::list};
  for (const auto& books : booksByPov(record.books)) {
    const std::string& pov = books.front()->pov;
    const BooksRecord::Made& first = *books.front();
    mustache::data item;
    const std::string name = bidiIsolated(first.povName.empty() ? pov : first.povName);
    item.set("name", name);
    item.set("reader", linkIn(session.folder, first.reader));
    if (!first.thumbnail.empty()) {
      item.set("thumbnail", linkIn(session.folder, first.thumbnail));
      item.set("thumbnailWidth", std::to_string(first.thumbnailWidth));
      item.set("thumbnailHeight", std::to_string(first.thumbnailHeight));
      item.set("alt", "Cover of " + (first.title.empty() ? name + "'s story" : first.title));
    }
    mustache::data links{mustache::data::type::list};
    for (const auto* book : books) {
      mustache::data link;
      link.set("level", std::to_string(book->levelOfDetail));
      link.set("reader", linkIn(session.folder, book->reader));
      link.set("pdf", linkIn(session.folder, book->pdf));
      link.set("pages", std::to_string(book->pages));
      links.push_back(link);
    }
    item.set("books", links);
    povs.push_back(item);
  }
  data.set("povs", povs);
  return data;
}

}  // namespace

void writeLibraryPage(const std::vector<LibrarySession>& sessions,
                      const std::filesystem::path& templatesDir,
                      const std::filesystem::path& outDir) {
  std::vector<const LibrarySession*> ordered;
  for (const auto& session : sessions) ordered.push_back(&session);
  std::stable_sort(ordered.begin(), ordered.end(), [](const auto* a, const auto* b) {
    const std::string& x = a->record.date;
    const std::string& y = b->record.date;
    if (x.empty() != y.empty()) return y.empty();
    if (x != y) return x > y;
    return a->folder < b->folder;
  });
  mustache::data list{mustache::data::type::list};
  size_t books = 0;
  for (const auto* session : ordered) {
    list.push_back(sessionData(*session));
    books += session->record.books.size();
  }
  mustache::data data;
  data.set("css", readTemplate(templatesDir, "gallery.css"));
  data.set("title", "GameComic: the library");
  data.set("counts", std::to_string(sessions.size()) +
                         (sessions.size() == 1 ? " session, " : " sessions, ") +
                         std::to_string(books) + (books == 1 ? " book" : " books"));
  data.set("sessions", list);
  writeFileAtomically(outDir / "index.html",
                      renderTemplate(templatesDir, "library.mustache", data));
}

}  // namespace gamecomic::publish
