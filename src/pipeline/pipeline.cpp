#include "pipeline/pipeline.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <thread>

#include "artifacts/book.h"
#include "artifacts/books_record.h"
#include "core/atomic_file.h"
#include "core/file_lock.h"
#include "core/hash.h"
#include "core/output_paths.h"
#include "core/style_sheet.h"
#include "core/text.h"
#include "director/camera_solver.h"
#include "director/directing_io.h"
#include "director/director.h"
#include "director/pictures.h"
#include "layout/layout.h"
#include "layout/layout_style.h"
#include "log/reader.h"
#include "panels/panels.h"
#include "pipeline/report.h"
#include "publish/publish.h"
#include "publish/publish_style.h"
#include "render/gl_context.h"
#include "render/session_views.h"
#include "scener/plot.h"
#include "scener/profile.h"
#include "scener/scened_io.h"
#include "scener/scener.h"
#include "scener/script_cache.h"
#include "world/level_names.h"
#include "world/wad_digest.h"
#include "world/world.h"

namespace gamecomic::pipeline {
namespace {

namespace fs = std::filesystem;

// A path as a file in `folder` should name it.
std::string relativeTo(const fs::path& path, const fs::path& folder) {
  return fs::relative(fs::absolute(path), fs::absolute(folder)).generic_string();
}

struct Made {
  Book book;
  director::DirectingScript directing;
  PanelSet panels;
  fs::path panelsDir;
  std::string id;
  int frames = 0;
};

BooksRecord recordOf(const Session& session, const BookRequest& request, const std::string& date) {
  BooksRecord record;
  record.log = request.log.filename().string();
  record.wad = session.world.wad;
  record.map = session.world.map;
  record.seconds = session.seconds();
  record.date = date;
  for (const Entity& entity : session.entities) {
    if (entity.entityClass == "player") record.players.push_back({entity.id, entity.name});
  }
  return record;
}

BooksRecord::Made recordOf(const publish::PublishedBook& book) {
  BooksRecord::Made made;
  made.id = book.id;
  made.title = book.title;
  made.pov = book.pov;
  made.povName = book.povName;
  made.levelOfDetail = book.levelOfDetail;
  made.pages = book.pageCount;
  made.reader = book.reader;
  made.thumbnail = book.thumbnail;
  made.thumbnailWidth = book.thumbnailWidth;
  made.thumbnailHeight = book.thumbnailHeight;
  made.pdf = book.pdf;
  made.coverPdf = book.coverPdf;
  made.cbz = book.cbz;
  return made;
}

// The folders of the books asked for, as publish names them.
std::vector<std::string> bookIdsFor(const std::vector<std::string>& povs,
                                    const std::vector<int>& levels) {
  std::vector<std::string> ids;
  for (const std::string& pov : povs) {
    for (const int level : levels) {
      Book book;
      book.pov = pov;
      book.levelOfDetail = level;
      ids.push_back(publish::bookIdFor(book));
    }
  }
  return ids;
}

// The books that the books.xml of an earlier run in `output` names: folders this program made.
std::set<std::string> booksMadeIn(const fs::path& output) {
  std::set<std::string> made;
  std::error_code error;
  if (!fs::is_regular_file(output / "books.xml", error)) return made;
  try {
    for (const auto& book : readBooksRecord(output / "books.xml").books) made.insert(book.id);
  } catch (const InputError&) {
    // A books.xml that cannot be read vouches for nothing.
  }
  return made;
}

// Before any work: a book's folder is replaced whole, so it must be one this program made, and
// no input of the run may lie inside it, in its old copy or in the folder books are made in;
// no stage folder may be a link out of the output folder.
void checkOutputFolder(const BookRequest& request, const std::vector<std::string>& povs,
                       const std::vector<int>& levels) {
  const std::vector<std::string> ids = bookIdsFor(povs, levels);
  std::map<std::string, std::string> povOfFolder;  // by folder name in lower case
  for (const std::string& pov : povs) {
    const std::string key = asciiLower(fileNameFor(pov));
    const auto [place, fresh] = povOfFolder.emplace(key, pov);
    if (fresh) continue;
    throw InputError({request.log.string(), 0},
                     "the points of view '" + place->second + "' and '" + pov +
                         "' would have folders that differ only by case, one folder on macOS, "
                         "Windows and exFAT; give --pov to make the books of one of them");
  }
  for (const std::string& pov : povs)
    refuseLinksWithin(request.output, fs::path("stages") / fileNameFor(pov));
  for (const std::string& id : ids)
    refuseLinksWithin(request.output, fs::path("stages") / id / "panels");
  std::vector<fs::path> replaced = {request.output / ".incoming"};
  for (const std::string& id : ids) {
    replaced.push_back(request.output / id);
    replaced.push_back(request.output / ("." + id + ".old"));
  }
  std::error_code error;
  const bool styleFile = fs::is_regular_file(request.styleSheet, error);
  refuseInputsInside({{"the session log", request.log},
                      {"the truth file", request.truth},
                      {"the style sheet", styleFile ? fs::path(request.styleSheet) : fs::path()},
                      {"the WAD", request.wad}},
                     replaced);
  const std::set<std::string> made = booksMadeIn(request.output);
  for (const std::string& id : ids) {
    const fs::path folder = request.output / id;
    if (!fs::exists(fs::symlink_status(folder, error)) || made.count(id)) continue;
    throw InputError({folder.string(), 0},
                     "was not made by gamecomic book (no books.xml beside it names it), and a "
                     "book's folder is replaced whole; move it away or give another -o");
  }
}

// The truth file of the request, checked against the session: its tick rate, and every player
// and other party of a beat an entity of the log.
Truth truthOfSession(const BookRequest& request, const Session& session) {
  Truth truth = readTruthFile(request.truth);
  const FileLoc where{request.truth.string(), 0};
  if (truth.tickrate != session.tickrate) {
    throw InputError(where, fmt::format("its tick rate is {}, the log's ({}) is {}", truth.tickrate,
                                        request.log.string(), session.tickrate));
  }
  for (const auto& [player, beats] : truth.players) {
    if (session.findEntity(player) < 0) {
      throw InputError(where, "the player '" + player + "' is not in " + request.log.string() +
                                  ": is it that session's truth?");
    }
    for (const KeyBeat& beat : beats) {
      if (beat.with.empty() || session.findEntity(beat.with) >= 0) continue;
      throw InputError(where,
                       fmt::format("the {} of '{}' at tick {} names '{}', who is not in {}: "
                                   "is it that session's truth?",
                                   beat.kind, player, beat.tick, beat.with, request.log.string()));
    }
  }
  return truth;
}

}  // namespace

BookSummary makeBooks(const BookRequest& request, const Progress& progress) {
  // Steps: reading, the interaction script, each book directed and rendered, the print
  // pictures, each book published, the gallery.
  int steps = 4;
  int step = 0;
  auto stage = [&](const std::string& what) {
    if (progress) progress(what, step, steps);
  };
  stage("reading " + request.log.filename().string());
  // Everything that can be checked is checked before the work starts.
  for (const int level : request.levels) {
    if (level < 1 || level > 4)
      throw UsageError("--lod: levels of detail are 1 to 4, not " + std::to_string(level));
  }
  if (request.levels.empty()) throw UsageError("--lod: give at least one level of detail");
  if (!request.date.empty() && !isIsoDate(request.date))
    throw UsageError("--date: '" + request.date + "' is not YYYY-MM-DD or YYYY-MM-DDThh:mm:ss");
  if (request.jobs < 0)
    throw UsageError("--jobs: " + std::to_string(request.jobs) + " threads make no sense");
  // A point of view or a level asked for twice is one book.
  std::vector<int> levels;
  for (const int level : request.levels) {
    if (std::find(levels.begin(), levels.end(), level) == levels.end()) levels.push_back(level);
  }
  const std::vector<std::string> formats =
      request.formats.empty() ? publish::formatNames() : publish::checkedFormats(request.formats);
  const auto epoch = publish::sourceDateEpoch();
  auto wantsFormat = [&](const char* format) {
    return std::find(formats.begin(), formats.end(), format) != formats.end();
  };
  const std::string bytes = readWholeFile(request.log);
  const Session session = parseSession(bytes, request.log.string());
  std::vector<std::string> povs;
  for (const std::string& pov : request.povs) {
    if (std::find(povs.begin(), povs.end(), pov) == povs.end()) povs.push_back(pov);
  }
  // When the session was played: --date, else the log's own date.
  const std::string date = request.date.empty() ? session.date : request.date;
  if (povs.empty()) {
    for (const Entity& entity : session.entities) {
      if (entity.entityClass == "player") povs.push_back(entity.id);
    }
    if (povs.empty())
      throw InputError({request.log.string(), 0},
                       "the log has no player to tell the story of; give --pov");
  }
  for (const std::string& pov : povs) scener::findPointOfView(session, pov);
  std::optional<Truth> truth;
  if (!request.truth.empty()) truth = truthOfSession(request, session);
  checkOutputFolder(request, povs, levels);
  const fs::path stylesDir = publish::dataDir() / "styles";
  const StyleSheet sheet = StyleSheet::load(request.styleSheet, {stylesDir});
  panels::PanelsConfig panelsConfig = panels::readPanelsConfig(sheet);
  if (request.style) {
    panelsConfig.stylize.style =
        *request.style == "focus" ? stylize::Style::kFocus : stylize::Style::kCartoon;
  }
  // More threads than cores (and their queues of pictures) cost memory and help nobody.
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  panelsConfig.jobs = request.jobs > 0 ? std::min(request.jobs, 2 * cores) : cores;
  layout::LayoutStyle layoutStyle = layout::readLayoutStyle(sheet);
  // Pictures are rendered again to cover their panels: a panel far wider (or taller) than its
  // picture keeps three quarters of it and shows more of the world around it.
  layoutStyle.keepPicture = 0.75;
  const publish::PublishStyle publishStyle = publish::readPublishStyle(sheet);
  const world::Wad wad = world::wadOfSession(session, request.log, request.wad, request.anyWad);
  const world::World world = world::loadWorld(wad, session.world.map, world::Navigation::kSkipped);
  panelsConfig.levelName = world::levelName(wad, session.world.map).value_or("");

  // One run at a time in a folder: a second one would mix its books with this one's.
  std::error_code error;
  if (fs::exists(request.output, error) && !fs::is_directory(request.output, error))
    throw InputError({request.output.string(), 0}, "-o names a file, not a folder");
  const FileLock lock(request.output / ".gamecomic.lock");
  if (!lock.held()) {
    throw InputError(
        {request.output.string(), 0},
        lock.holder() + " is making books in this folder now; let it finish, or give another -o");
  }

  // One interaction script for every point of view (paper §5), one renderer for every book.
  const scener::Profile profile = scener::defaultProfile();
  const ContentHash logHash = ContentHash().add(bytes);
  scener::CacheOptions cacheOptions;
  cacheOptions.dir = request.cacheDir;
  steps += 2 * static_cast<int>(povs.size() * levels.size());
  ++step;
  stage("finding what matters");
  const scener::ScriptResult script =
      scener::obtainInteractionScript(session, logHash.value(), profile, cacheOptions);
  ++step;
  BookSummary summary;
  if (!script.warning.empty()) summary.warnings.push_back(script.warning);
  render::GlContext context;
  render::SessionViews views(world, session, context);
  director::CameraSolver solver(world, session, views,
                                director::solverConfigFor(panelsConfig.width, panelsConfig.height));
  panels::PanelCache panelCache;

  const fs::path stages = request.output / "stages";
  std::vector<Made> made;
  for (const std::string& pov : povs) {
    // Folder names are made from ids safely: an id is no path.
    const fs::path povDir = folderWithin(request.output, fs::path("stages") / fileNameFor(pov));
    scener::ScenerConfig scenerConfig;
    scenerConfig.pov = pov;
    scenerConfig.logPath = relativeTo(request.log, povDir);
    scenerConfig.logHash = logHash.hex();
    const scener::ScenedStory story =
        scener::sceneStory(session, script.script, profile, scenerConfig, &summary.warnings);
    scener::writeScenedFile(story, povDir / "scened.xml");
    scener::plotStory(story, povDir / "figure3.svg");
    for (const int level : levels) {
      stage(fmt::format("directing and rendering {}-lod{}", fileNameFor(pov), level));
      const std::string stageName = fmt::format("{}-lod{}", fileNameFor(pov), level);
      const fs::path dir = stages / stageName;
      folderWithin(request.output, fs::path("stages") / stageName / "panels");
      director::DirectorConfig directorConfig;
      directorConfig.level = level;
      directorConfig.levelName = panelsConfig.levelName;
      directorConfig.scenedPath = relativeTo(povDir / "scened.xml", dir);
      directorConfig.logPath = relativeTo(request.log, dir);
      director::DirectingScript directing = director::directStory(story, session, directorConfig);
      director::solveCameras(directing, solver);
      director::writeDirectingFile(directing, dir / "directing.xml");
      director::drawDirectingMap(dir / "figure6.svg", world, session, directing);
      Made entry;
      entry.frames = static_cast<int>(directing.frameCount());
      entry.panelsDir = dir / "panels";
      entry.panels =
          panels::makePanels(directing, session, views, panelsConfig, entry.panelsDir, &panelCache);
      entry.book = layout::layoutBook(entry.panels, layoutStyle, request.seed);
      entry.book.panelsFile = "panels/panels.xml";
      entry.book.styleSheet = recordedStyleSheet(request.styleSheet, dir);
      if (!date.empty()) entry.book.date = date;
      writeBook(entry.book, dir / "book.xml");
      entry.directing = std::move(directing);
      entry.id = publish::bookIdFor(entry.book);
      if (entry.frames == 0) {
        summary.warnings.push_back(entry.id + " tells nothing: the session holds no event of " +
                                   pov + "'s at level " + std::to_string(level) +
                                   ", so the book is its cover alone");
      }
      made.push_back(std::move(entry));
      ++step;
    }
  }

  // Pictures placed larger than they were rendered (big panels, stretched rows, the cover art)
  // are rendered again at the size the largest placement of any book needs, once each.
  const double neededDpi = std::max(
      wantsFormat("pdf") ? publishStyle.printDpi : 0.0,
      wantsFormat("png") || wantsFormat("cbz") || wantsFormat("html") ? publishStyle.pngDpi : 0.0);
  for (const Made& entry : made) {
    std::map<std::string, const Panel*> panelOf;
    for (const Panel& panel : entry.panels.panels) panelOf[panel.id] = &panel;
    if (entry.panels.cover) panelOf[entry.panels.cover->id] = &*entry.panels.cover;
    auto need = [&](const BookPanel& placed) {
      const Panel& panel = *panelOf.at(placed.panel);
      const Rect& crop = placed.crop;
      panelCache.needPrint(entry.panelsDir / panel.image, publish::placedScale(placed, neededDpi),
                           std::max(-crop.x, crop.right() - panel.width),
                           std::max(-crop.y, crop.bottom() - panel.height));
    };
    for (const BookPage& page : entry.book.pages) {
      for (const BookPanel& art : page.art) need(art);
      for (const BookRow& row : page.rows) {
        for (const BookPanel& placed : row.panels) need(placed);
      }
    }
  }
  stage("rendering pictures for print");
  for (Made& entry : made) {
    panels::addPrints(entry.directing, session, views, panelsConfig, entry.panels, entry.panelsDir,
                      panelCache);
  }

  ++step;
  std::map<std::string, std::vector<publish::LevelLink>> levelsByPov;
  for (const Made& entry : made)
    levelsByPov[entry.book.pov].push_back({entry.id, entry.book.levelOfDetail});
  // The report's figures of every book first: a book's figures compare it with the next level's.
  std::vector<BookFigures> figures;
  std::vector<std::optional<BeatCoverage>> coverage(made.size());
  if (request.report) {
    std::vector<ReportPlayer> players;
    for (size_t i = 0; i < session.entities.size(); ++i) {
      const Entity& entity = session.entities[i];
      if (entity.entityClass == "player")
        players.push_back({entity.id, static_cast<int>(i) + 1, entity.color});
    }
    for (size_t i = 0; i < made.size(); ++i) {
      figures.push_back(
          measureBook(made[i].book, made[i].panels, made[i].panelsDir, made[i].frames, players));
      if (truth)
        coverage[i] = measureBeats(truth->players[made[i].book.pov], made[i].book, made[i].panels,
                                   session.tickrate);
    }
    for (size_t i = 0; i < made.size(); ++i) {
      for (size_t j = 0; j < made.size() && coverage[i]; ++j) {
        if (!coverage[j] || made[j].book.pov != made[i].book.pov ||
            made[j].book.levelOfDetail != made[i].book.levelOfDetail + 1)
          continue;
        int here = 0, there = 0;
        for (size_t b = 0; b < coverage[i]->shown.size(); ++b) {
          here += coverage[i]->shown[b];
          there += coverage[i]->shown[b] && coverage[j]->shown[b];
        }
        coverage[i]->shownAtNextLevel = here ? static_cast<double>(there) / here : 1.0;
      }
    }
  }
  BooksRecord record = recordOf(session, request, date);
  std::vector<publish::PublishedBook> published;
  // Each book is published beside its place and then takes it whole, so no page of an older
  // book of the same name survives beside the new one.
  const ScratchFolder scratch(request.output / ".incoming");
  const fs::path& incoming = scratch.path();
  std::vector<std::string> keywords = {session.world.map, session.world.wad};
  if (!panelsConfig.levelName.empty()) keywords.push_back(panelsConfig.levelName);
  for (const auto& player : record.players)
    keywords.push_back(player.name.empty() ? player.id : player.name);
  std::string profileWarning;
  const std::string outputProfile = wantsFormat("pdf") ? publish::srgbProfile(profileWarning) : "";
  if (!profileWarning.empty()) summary.warnings.push_back(profileWarning);
  for (size_t i = 0; i < made.size(); ++i) {
    const Made& entry = made[i];
    stage("publishing " + entry.id);
    publish::PublishOptions options;
    options.formats = formats;
    options.outDir = incoming;
    options.bookId = entry.id;
    options.bookFile = (entry.panelsDir.parent_path() / "book.xml").string();
    options.templatesDir = publish::dataDir() / "templates" / "html";
    options.sourceDateEpoch = epoch;
    options.levels = levelsByPov[entry.book.pov];
    options.keywords = keywords;
    options.outputProfile = outputProfile;
    options.showProgress = false;  // the stages say where the work is
    publish::PublishedBook done =
        publish::publishBook(entry.book, entry.panels, entry.panelsDir, publishStyle, options);
    replaceFolder(incoming / entry.id, request.output / entry.id);
    for (const auto& warning : done.warnings) summary.warnings.push_back(warning);
    summary.books.push_back({entry.id, entry.frames, done.pageCount});
    if (request.report) {
      writeFileAtomically(request.output / entry.id / "report.json",
                          reportJson(entry.id, entry.book, figures[i], coverage[i]));
    }
    record.books.push_back(recordOf(done));
    published.push_back(std::move(done));
    ++step;
  }
  stage("writing the gallery");
  if (wantsFormat("html")) {
    publish::writeGallery(published, publishStyle, publish::dataDir() / "templates" / "html",
                          request.output);
  }
  writeBooksRecord(record, request.output / "books.xml");
  summary.panelsRendered = panelCache.misses();
  summary.panelsShared = panelCache.hits();
  summary.printsRendered = panelCache.printsRendered();
  step = steps;
  stage("done");
  return summary;
}

}  // namespace gamecomic::pipeline
