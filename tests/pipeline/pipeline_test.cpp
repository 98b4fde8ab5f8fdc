// From a short simulated session to every format, in one call, twice (with 2 threads and with
// 1): the same bytes.
#include "pipeline/pipeline.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <tuple>

#include "artifacts/books_record.h"
#include "core/atomic_file.h"
#include "log/writer.h"
#include "pipeline/report.h"
#include "sim/simulator.h"
#include "support/test_paths.h"
#include "world/wad.h"
#include "world/world.h"

using namespace gamecomic;
namespace fs = std::filesystem;

namespace {

fs::path simulatedLog(const fs::path& dir) {
  static const world::World world = world::loadWorld(world::kFreedoom2Path, "MAP01");
  sim::Scenario scenario;
  scenario.map = "MAP01";
  scenario.seconds = 25;
  scenario.seed = 2;
  scenario.players = sim::defaultPlayers({"green", "blue"});
  const fs::path log = dir / "session.xml";
  const sim::SimulationResult result = sim::simulate(scenario, world, "freedoom2.wad");
  writeSessionFile(result.session, log);
  writeTruthFile(truthOf(result.truth, result.session.tickrate, result.session.playerIds()),
                 dir / "truth.xml");
  return log;
}

pipeline::BookRequest requestFor(const fs::path& log, const fs::path& output) {
  pipeline::BookRequest request;
  request.log = log;
  request.povs = {"green"};
  request.levels = {1, 3};
  request.output = output;
  request.jobs = 2;
  return request;
}

// A book of one page and one row of these panels.
Book bookOf(const std::vector<std::string>& ids) {
  BookRow row;
  for (const std::string& id : ids) {
    BookPanel placed;
    placed.panel = id;
    row.panels.push_back(placed);
  }
  BookPage page;
  page.rows = {row};
  Book book;
  book.pages = {page};
  return book;
}

int run(const std::string& command) { return std::system((command + " > /dev/null 2>&1").c_str()); }

// A figure of a report.json: the number after "name": (the first one).
double figure(const std::string& report, const std::string& name) {
  const size_t at = report.find("\"" + name + "\": ");
  if (at == std::string::npos) return -1;
  return std::stod(report.substr(at + name.size() + 4));
}

// The beats of one kind in a report and how many of them are shown.
std::pair<int, int> beatsOfKind(const std::string& report, const std::string& kind) {
  const size_t at = report.find("\"" + kind + "\": {");
  if (at == std::string::npos) return {-1, -1};
  const std::string rest = report.substr(at);
  return {static_cast<int>(figure(rest, "beats")), static_cast<int>(figure(rest, "shown"))};
}

}  // namespace

TEST_CASE("a simulated session becomes books in every format, the same bytes with 1 and 2 jobs") {
  const fs::path dir = testing::scratchDir("book-end-to-end");
  const fs::path log = simulatedLog(dir);
  pipeline::BookRequest reported = requestFor(log, dir / "first");
  reported.report = true;
  reported.truth = dir / "truth.xml";
  const pipeline::BookSummary first = pipeline::makeBooks(reported);
  REQUIRE(first.books.size() == 2);
  CHECK(first.books[0].id == "green-lod1");
  CHECK(first.books[0].frames > 0);
  CHECK(first.books[1].frames >= first.books[0].frames);
  // The second level needs the pictures of the first again: they are made once.
  CHECK(first.panelsShared > 0);
  for (const char* file :
       {"green-lod1/green-lod1.pdf", "green-lod1/green-lod1.cbz", "green-lod3/green-lod3.pdf",
        "index.html", "stages/green/scened.xml", "stages/green/figure3.svg",
        "stages/green-lod3/directing.xml", "stages/green-lod3/figure6.svg",
        "stages/green-lod3/panels/panels.xml", "stages/green-lod3/book.xml"}) {
    INFO(file);
    CHECK(fs::exists(dir / "first" / file));
  }
  CHECK(run("qpdf --check '" + (dir / "first/green-lod3/green-lod3.pdf").string() + "'") == 0);
  // The cover names the level as Freedoom names MAP01, and no file or map id.
  const auto [coverStatus, coverText] = testing::runCommand(
      "pdftotext -f 1 -l 1 '" + (dir / "first/green-lod1/green-lod1.pdf").string() + "' -");
  std::string cover;  // its words, whatever lines the title was set in
  std::istringstream coverWords(coverText);
  for (std::string word; coverWords >> word;) cover += (cover.empty() ? "" : " ") + word;
  INFO(coverText);
  CHECK(coverStatus == 0);
  CHECK(cover.find("Green in the Hydroelectric Plant") != std::string::npos);
  CHECK(cover.find("The highlights") != std::string::npos);
  CHECK(cover.find(".xml") == std::string::npos);
  CHECK(cover.find("MAP01") == std::string::npos);
  // The reader names speakers by name, never by id, and has no link to nowhere.
  int readerPages = 0, lettered = 0;
  for (const auto& entry : fs::directory_iterator(dir / "first/green-lod3/reader")) {
    if (entry.path().extension() != ".html") continue;
    const std::string html = readWholeFile(entry.path());
    INFO(entry.path().string());
    CHECK(html.find("href=\"\"") == std::string::npos);
    CHECK(html.find(". green: ") == std::string::npos);
    CHECK(html.find(". blue: ") == std::string::npos);
    ++readerPages;
    // The lettering at a size a screen reads, in Chromium: every line of the page view at
    // least 13 CSS px high on a 1280x900 desktop, and every line the guided view shows on a
    // phone, panel by panel through the page, 16 px.
    const std::string script =
        "'" + (testing::sourceDir() / "tests/publish/check_reader.js").string() + "'";
    const std::string url = "'file://" + entry.path().string();
    for (const auto& [viewport, view, figure, least] :
         {std::tuple{"1280x900", "'", "lettering-px: ", 13.0},
          std::tuple{"375x812 WALK=1", "?view=guided'", "walk-lettering-px: ", 16.0}}) {
      const auto [status, output] = testing::runCommand(
          std::string("VIEWPORT=") + viewport + " node " + script + " chromium " + url + view);
      INFO(viewport << "\n" << output);
      CHECK(status == 0);
      CHECK(output.find("error:") == std::string::npos);
      const size_t at = output.find(figure);
      if (at != std::string::npos) CHECK(std::stod(output.substr(at + strlen(figure))) >= least);
      lettered += at != std::string::npos;
    }
  }
  CHECK(readerPages > 2);
  CHECK(lettered > 2);
  // Every picture of the PDF is at 300 ppi where it is placed, the cover art included: the
  // pictures placed larger than they were rendered were rendered again larger.
  CHECK(first.printsRendered > 0);
  for (const char* book : {"green-lod1/green-lod1.pdf", "green-lod3/green-lod3.pdf"}) {
    const fs::path list = dir / "images.txt";
    REQUIRE(run("pdfimages -list '" + (dir / "first" / book).string() + "' | tee '" +
                list.string() + "'") == 0);
    std::istringstream lines(readWholeFile(list));
    std::string line;
    std::getline(lines, line);
    std::getline(lines, line);
    int images = 0;
    while (std::getline(lines, line)) {
      std::istringstream words(line);
      std::vector<std::string> columns;
      for (std::string word; words >> word;) columns.push_back(word);
      REQUIRE(columns.size() >= 14);
      INFO(book << ": " << line);
      CHECK(std::stoi(columns[12]) >= 299);  // x-ppi
      CHECK(std::stoi(columns[13]) >= 299);  // y-ppi
      ++images;
    }
    CHECK(images > 1);
  }
  const std::string report = readWholeFile(dir / "first/green-lod3/report.json");
  CHECK(report.find("\"level\": 3") != std::string::npos);
  CHECK(report.find("\"main_visible_share\": ") != std::string::npos);
  CHECK(report.find("\"truth\": {") != std::string::npos);
  CHECK(report.find("\"conversation\": {\"beats\": ") != std::string::npos);

  pipeline::BookRequest oneJob = requestFor(log, dir / "second");  // without a report this time
  oneJob.jobs = 1;
  pipeline::makeBooks(oneJob);
  CHECK(fs::exists(dir / "second/green-lod3/green-lod3.pdf"));
  CHECK_FALSE(fs::exists(dir / "second/green-lod3/report.json"));
  int compared = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir / "second")) {
    if (!entry.is_regular_file()) continue;
    const fs::path file = fs::relative(entry.path(), dir / "second");
    INFO(file.string());
    REQUIRE(fs::exists(dir / "first" / file));
    CHECK(readWholeFile(dir / "first" / file) == readWholeFile(entry.path()));
    ++compared;
  }
  CHECK(compared > 50);
}

TEST_CASE("a book request that does not fit is refused before any work") {
  const fs::path dir = testing::scratchDir("book-refused");
  pipeline::BookRequest request =
      requestFor(testing::sourceDir() / "samples/logs/courtyard.xml", dir / "out");
  request.levels = {5};
  CHECK_THROWS_AS(pipeline::makeBooks(request), UsageError);
  request.levels = {1};
  request.povs = {"nobody"};
  CHECK_THROWS_AS(pipeline::makeBooks(request), InputError);
  request.povs = {"green"};
  request.formats = {"docx"};
  CHECK_THROWS_WITH(pipeline::makeBooks(request), Catch::Contains("unknown format 'docx'"));
  request.formats = {};
  Truth stranger;
  stranger.players["red"] = {};
  writeTruthFile(stranger, dir / "truth.xml");
  request.truth = dir / "truth.xml";
  CHECK_THROWS_WITH(pipeline::makeBooks(request), Catch::Contains("the player 'red' is not in"));
  Truth strangerKilled;
  strangerKilled.players["green"] = {{35, "green", "kill", "m99", "imp"}};
  writeTruthFile(strangerKilled, dir / "truth.xml");
  CHECK_THROWS_WITH(pipeline::makeBooks(request),
                    Catch::Contains("the kill of 'green' at tick 35 names 'm99', who is not in"));
  CHECK_FALSE(fs::exists(dir / "out"));
}

TEST_CASE("an input inside a folder that book replaces is refused before any work and kept") {
  const fs::path dir = testing::scratchDir("book-input-inside");
  const fs::path sample = testing::sourceDir() / "samples/logs/courtyard.xml";
  fs::create_directories(dir / "out/green-lod1");
  fs::copy_file(sample, dir / "out/green-lod1/session.xml");
  pipeline::BookRequest request = requestFor(dir / "out/green-lod1/session.xml", dir / "out");
  request.levels = {1};
  CHECK_THROWS_WITH(pipeline::makeBooks(request),
                    Catch::Contains("session.xml: the session log lies inside") &&
                        Catch::Contains("green-lod1, which this run replaces whole"));
  CHECK(fs::exists(dir / "out/green-lod1/session.xml"));

  fs::create_directories(dir / "out/.incoming");
  std::ofstream(dir / "out/.incoming/mine.toml") << "extends = \"classic\"\n";
  request.log = sample;
  request.styleSheet = (dir / "out/.incoming/mine.toml").string();
  CHECK_THROWS_WITH(pipeline::makeBooks(request),
                    Catch::Contains("mine.toml: the style sheet lies inside"));
  CHECK(fs::exists(dir / "out/.incoming/mine.toml"));
  CHECK_FALSE(fs::exists(dir / "out/stages"));
}

TEST_CASE("a folder of a book's name that book did not make is kept and the run refused") {
  const fs::path dir = testing::scratchDir("book-not-ours");
  fs::create_directories(dir / "out/green-lod1");
  std::ofstream(dir / "out/green-lod1/notes.txt") << "my notes";
  pipeline::BookRequest request =
      requestFor(testing::sourceDir() / "samples/logs/courtyard.xml", dir / "out");
  request.levels = {1};
  CHECK_THROWS_WITH(pipeline::makeBooks(request),
                    Catch::Contains("green-lod1: was not made by gamecomic book"));
  CHECK(readWholeFile(dir / "out/green-lod1/notes.txt") == "my notes");
  CHECK_FALSE(fs::exists(dir / "out/stages"));
}

TEST_CASE("points of view whose folders differ only by case are refused before any work") {
  const fs::path dir = testing::scratchDir("book-case-twins");
  std::string log = readWholeFile(testing::sourceDir() / "samples/logs/courtyard.xml");
  log.replace(log.find("<entity "), 0,
              "<entity id=\"Green\" class=\"player\" x=\"0\" y=\"0\"/>\n  ");
  std::ofstream(dir / "twins.xml") << log;
  pipeline::BookRequest request = requestFor(dir / "twins.xml", dir / "out");
  request.povs = {"green", "Green"};
  request.levels = {1};
  CHECK_THROWS_WITH(
      pipeline::makeBooks(request),
      Catch::Contains("'green' and 'Green' would have folders that differ only by case"));
  CHECK_FALSE(fs::exists(dir / "out"));
}

TEST_CASE("a stage folder planted as a link out of the output folder is refused") {
  const fs::path dir = testing::scratchDir("book-stages-link");
  fs::create_directories(dir / "elsewhere");
  fs::create_directories(dir / "out");
  fs::create_directory_symlink(dir / "elsewhere", dir / "out/stages");
  pipeline::BookRequest request =
      requestFor(testing::sourceDir() / "samples/logs/courtyard.xml", dir / "out");
  request.levels = {1};
  CHECK_THROWS_WITH(pipeline::makeBooks(request),
                    Catch::Contains("stages: is a symbolic link, and none is followed inside"));
  CHECK(fs::is_empty(dir / "elsewhere"));
}

TEST_CASE("one run at a time makes books in a folder, and a book made again replaces the old") {
  const fs::path dir = testing::scratchDir("book-folder");
  pipeline::BookRequest request =
      requestFor(testing::sourceDir() / "samples/logs/courtyard.xml", dir / "out");
  request.levels = {1};
  request.formats = {"html", "pdf"};
  pipeline::makeBooks(request);
  std::ofstream(dir / "out/green-lod1/reader/0099.html") << "a page of an older book";
  std::ofstream(dir / "out/green-lod1/old.pdf") << "%PDF-";
  pipeline::makeBooks(request);
  CHECK(fs::exists(dir / "out/green-lod1/green-lod1.pdf"));
  CHECK_FALSE(fs::exists(dir / "out/green-lod1/reader/0099.html"));
  CHECK_FALSE(fs::exists(dir / "out/green-lod1/old.pdf"));
  CHECK_FALSE(fs::exists(dir / "out/.incoming"));
  CHECK_FALSE(fs::exists(dir / "out/.gamecomic.lock"));
  const BooksRecord record = readBooksRecord(dir / "out/books.xml");
  REQUIRE(record.books.size() == 1);
  CHECK(record.books[0].reader == "green-lod1/reader/0001.html");
  CHECK(record.map == "MAP01");

  // Another run holds the folder: this one says who and leaves it alone.
  const int fd = ::open((dir / "out/.gamecomic.lock").c_str(), O_RDWR | O_CREAT, 0644);
  REQUIRE(fd >= 0);
  REQUIRE(::write(fd, "process 42 on elsewhere\n", 24) == 24);
  REQUIRE(::flock(fd, LOCK_EX | LOCK_NB) == 0);
  CHECK_THROWS_WITH(pipeline::makeBooks(request),
                    Catch::Contains("process 42 on elsewhere is making books in this folder"));
  ::close(fd);

  // -o naming a file is the user's mistake, told as such.
  std::ofstream(dir / "a-file") << "not a folder";
  request.output = dir / "a-file";
  CHECK_THROWS_WITH(pipeline::makeBooks(request), Catch::Contains("not a folder"));
}

TEST_CASE("a book that tells nothing is made with a warning") {
  const fs::path dir = testing::scratchDir("book-empty");
  std::string log = readWholeFile(testing::sourceDir() / "samples/logs/courtyard.xml");
  log = log.substr(0, log.find("    <tick")) + "</gamelog>\n";
  std::ofstream(dir / "quiet.xml") << log;
  pipeline::BookRequest request = requestFor(dir / "quiet.xml", dir / "out");
  request.levels = {1};
  request.formats = {"pdf"};
  const pipeline::BookSummary summary = pipeline::makeBooks(request);
  REQUIRE(summary.books.size() == 1);
  CHECK(summary.books[0].frames == 0);
  REQUIRE(summary.warnings.size() == 1);
  CHECK_THAT(summary.warnings[0], Catch::Contains("green-lod1 tells nothing"));
}

TEST_CASE("a poster-sized page is drawn coarser on screens, not refused") {
  const fs::path dir = testing::scratchDir("book-poster");
  std::string sheet = readWholeFile(testing::sourceDir() / "styles/classic.toml");
  sheet.replace(sheet.find("size = \"us-comic\""), 17, "size = \"100in 100in\"");
  std::ofstream(dir / "poster.toml") << sheet;
  pipeline::BookRequest request =
      requestFor(testing::sourceDir() / "samples/logs/courtyard.xml", dir / "out");
  request.levels = {1};
  request.formats = {"png"};
  request.styleSheet = (dir / "poster.toml").string();
  const pipeline::BookSummary summary = pipeline::makeBooks(request);
  REQUIRE(summary.warnings.size() == 1);
  CHECK_THAT(summary.warnings[0], Catch::Contains("8192 pixels a side at most"));
  const std::string png = readWholeFile(dir / "out/green-lod1/png/0001.png");
  auto be32 = [&](size_t at) {
    return static_cast<unsigned>(static_cast<unsigned char>(png[at])) << 24 |
           static_cast<unsigned>(static_cast<unsigned char>(png[at + 1])) << 16 |
           static_cast<unsigned>(static_cast<unsigned char>(png[at + 2])) << 8 |
           static_cast<unsigned>(static_cast<unsigned char>(png[at + 3]));
  };
  CHECK(be32(16) == 8192);  // the IHDR's width and height
  CHECK(be32(20) == 8192);
  // The style file is recorded relative to the book, which publish then finds it from,
  // wherever it is run.
  const fs::path stage = dir / "out/stages/green-lod1";
  const Book book = readBook(stage / "book.xml");
  CHECK(fs::path(book.styleSheet).is_relative());
  CHECK(fs::equivalent(stage / book.styleSheet, dir / "poster.toml"));
}

TEST_CASE("a key beat counts as shown when a panel of the book shows it") {
  PanelSet panels;
  Panel firing;
  firing.id = "p1";
  firing.tick = 100;
  firing.entities = {{"green", {}, {}}, {"m3", {}, {}}};  // seen in the picture
  Panel talking;
  talking.id = "p2";
  talking.tick = 400;
  talking.entities = {{"green", {}, {}}};
  talking.balloons.push_back({BalloonKind::kShout, "green", "Behind you!", {}, std::nullopt, 0});
  Panel goesOn;  // the rest of a long line, in the next panel
  goesOn.id = "p3";
  goesOn.tick = 600;
  goesOn.balloons.push_back({BalloonKind::kSpeech, "green", "and then run.", {}, std::nullopt, 0});
  Panel leftOut;  // made, but not laid out in the book
  leftOut.id = "p4";
  leftOut.tick = 300;
  leftOut.entities = {{"m4", {}, {}}};
  panels.panels = {firing, talking, goesOn, leftOut};
  const Book book = bookOf({"p1", "p2", "p3"});
  const std::vector<KeyBeat> beats{
      {120, "green", "kill", "m3", "imp"},         // 20 ticks after a panel with the imp in it
      {300, "green", "kill", "m4", "imp"},         // only in a panel the book left out
      {100, "green", "death", "m9", "zombieman"},  // near a panel, but the killer is not in it
      {401, "green", "conversation", "blue", "Behind you!"},
      {590, "green", "conversation", "blue", "Take the shells and then run."},
      {700, "green", "conversation", "blue", "Never mind."},
  };
  const pipeline::BeatCoverage coverage = pipeline::measureBeats(beats, book, panels, 35);
  CHECK(coverage.all.beats == 6);
  CHECK(coverage.all.shown == 3);
  CHECK(coverage.byKind.at("kill").shown == 1);
  CHECK(coverage.byKind.at("death").shown == 0);
  CHECK(coverage.byKind.at("powerup").beats == 0);
  CHECK(coverage.byKind.at("conversation").shown == 2);
  CHECK(coverage.share() == Approx(0.5));
  CHECK(coverage.shown == std::vector<bool>{true, false, false, true, true, false});
  CHECK(coverage.framesPerShownKill == Approx(1));  // p1 alone is within a second of the kill
  // The beats (in the order given) run from tick 120 to 700, the laid-out panels from 100 to 600.
  CHECK(coverage.spanCovered == Approx((600.0 - 120) / (700 - 120)));
}

TEST_CASE("a book's figures count the panels that show nobody and the speakers not seen") {
  PanelSet panels;
  Panel empty;
  empty.id = "p1";
  Panel unseen;  // the speaker talks from outside the picture
  unseen.id = "p2";
  unseen.entities = {{"m3", {}, {}}};
  unseen.balloons.push_back({BalloonKind::kSpeech, "green", "Where are you?", {}, std::nullopt, 0});
  unseen.balloons.push_back({BalloonKind::kCaption, "", "Later…", {}, std::nullopt, 0});
  Panel seen;
  seen.id = "p3";
  seen.entities = {{"green", {}, {}}};
  seen.balloons.push_back({BalloonKind::kShout, "green", "Here!", {}, std::nullopt, 0});
  panels.panels = {empty, unseen, seen};
  const Book book = bookOf({"p1", "p2", "p3"});
  const pipeline::BookFigures figures = pipeline::measureBook(book, panels, ".", 3);
  CHECK(figures.panels == 3);
  CHECK(figures.panelsWithNoEntity == 1);
  CHECK(figures.speakerInPictureShare == Approx(0.5));
}

TEST_CASE("a kill counts as shown with its shot when a panel before it holds both") {
  Panel shot;  // 30 ticks before the first kill: its shot, and close enough to show it
  shot.id = "p1";
  shot.tick = 100;
  shot.entities = {{"green", {}, {}}, {"m3", {}, {}}};
  Panel early;  // the killer alone, before the second kill
  early.id = "p2";
  early.tick = 330;
  early.entities = {{"green", {}, {}}};
  Panel fall;  // the second kill's fall: at the kill, not before it
  fall.id = "p3";
  fall.tick = 400;
  fall.mainEntity = "m4";
  fall.entities = {{"green", {}, {}}, {"m4", {}, {}}};
  Panel body;  // a third kill's body, seen in a panel about something else: shown, not told
  body.id = "p4";
  body.tick = 910;
  body.mainEntity = "green";
  body.entities = {{"green", {}, {}}, {"m6", {}, {}}};
  PanelSet panels;
  panels.panels = {shot, early, fall, body};
  const std::vector<KeyBeat> beats{
      {130, "green", "kill", "m3", "imp"},
      {400, "green", "kill", "m4", "imp"},
      {700, "green", "kill", "m5", "imp"},  // not shown: left out of the share
      {900, "green", "kill", "m6", "imp"},  // told by neither its shot nor its fall: left out
  };
  const pipeline::BeatCoverage coverage =
      pipeline::measureBeats(beats, bookOf({"p1", "p2", "p3", "p4"}), panels, 35);
  CHECK(coverage.byKind.at("kill").shown == 3);
  CHECK(coverage.killsWithShot == Approx(0.5));
  const std::string json = pipeline::reportJson("green-lod4", Book{}, {}, coverage);
  CHECK_THAT(json, Catch::Contains("\"kills_with_shot_share\": 0.5000"));
}

TEST_CASE(
    "a book's figures measure the point of view's size, dark pictures, shots' sounds and "
    "players' colours within the crops") {
  const fs::path dir = testing::scratchDir("report-pictures");
  const cv::Vec3b dark(20, 20, 20), bright(200, 200, 200), blue(255, 0, 0), green(0, 200, 0),
      red(0, 0, 255), grey(128, 128, 128);
  // Four 100 x 100 pictures with their entity masks (green 1, blue 2, gray 3).
  struct Picture {
    cv::Mat image = cv::Mat(100, 100, CV_8UC3);
    cv::Mat mask = cv::Mat(100, 100, CV_16U, cv::Scalar(0));
  };
  std::vector<Picture> pictures(4);
  pictures[0].image.setTo(dark);
  pictures[1].image.setTo(bright);
  // Blue: 30 pixels of blue and 10 of grey; green: 20 of green; the gray player has no hue.
  pictures[1].mask(cv::Rect(0, 0, 10, 4)).setTo(2);
  pictures[1].image(cv::Rect(0, 0, 10, 3)).setTo(blue);
  pictures[1].image(cv::Rect(0, 3, 10, 1)).setTo(grey);
  pictures[1].mask(cv::Rect(0, 10, 20, 1)).setTo(1);
  pictures[1].image(cv::Rect(0, 10, 20, 1)).setTo(green);
  pictures[1].mask(cv::Rect(0, 20, 5, 5)).setTo(3);
  // Dark within its crop (the top left 60 x 60), bright beyond, where green's red pixels lie.
  pictures[2].image.setTo(bright);
  pictures[2].image(cv::Rect(0, 0, 60, 60)).setTo(dark);
  pictures[2].mask(cv::Rect(0, 80, 10, 1)).setTo(1);
  pictures[2].image(cv::Rect(0, 80, 10, 1)).setTo(red);
  pictures[3].image.setTo(bright);

  PanelSet panels;
  Book book = bookOf({"p1", "p2", "p3", "p4"});
  book.pov = "green";
  const Rect crops[4] = {{0, 0, 100, 100}, {0, 0, 50, 50}, {0, 0, 60, 60}, {0, 0, 100, 100}};
  // Green's boxes fill 0.2, 0.02 and 0.111 of the crops; p4's main entity is blue.
  const Rect boxes[4] = {{10, 10, 40, 50}, {0, 0, 10, 5}, {40, 40, 20, 20}, {0, 0, 50, 50}};
  const char* descriptions[4] = {"Green fires the shotgun at the imp",
                                 "Green fires the pistol at the imp", "Green in the hall",
                                 "Blue in the hall"};
  for (size_t i = 0; i < 4; ++i) {
    const std::string id = "p" + std::to_string(i + 1);
    cv::imwrite((dir / (id + ".png")).string(), pictures[i].image);
    cv::imwrite((dir / (id + ".ids.png")).string(), pictures[i].mask);
    Panel panel;
    panel.id = id;
    panel.image = id + ".png";
    panel.mask = id + ".ids.png";
    panel.width = panel.height = 100;
    panel.mainEntity = i == 3 ? "blue" : "green";
    panel.entities = {{panel.mainEntity, {}, boxes[i]}};
    panels.panels.push_back(panel);
    BookPanel& placed = book.pages[0].rows[0].panels[i];
    placed.crop = crops[i];
    placed.description = descriptions[i];
  }
  book.pages[0].rows[0].panels[0].balloons.push_back(
      {BalloonKind::kSound, "", "BLAM", {}, std::nullopt, 0});
  const std::vector<pipeline::ReportPlayer> players = {
      {"green", 1, "green"}, {"blue", 2, "blue"}, {"gray", 3, "gray"}};
  const pipeline::BookFigures figures = pipeline::measureBook(book, panels, dir, 4, players);
  CHECK(figures.mainShareMedian == Approx(400.0 / 3600));
  CHECK(figures.mainUnder4Share == Approx(1.0 / 3));
  CHECK(figures.darkPanelShare == Approx(0.5));
  CHECK(figures.soundOnShotShare == Approx(0.5));
  CHECK(figures.playerHueShare == std::map<std::string, double>{{"blue", 0.75}, {"green", 1.0}});
  const std::string json = pipeline::reportJson("green-lod1", book, figures);
  CHECK_THAT(json,
             Catch::Contains("\"main_share_median\": 0.1111,\n") &&
                 Catch::Contains("\"main_under_4_share\": 0.3333,\n") &&
                 Catch::Contains("\"dark_panel_share\": 0.5000,\n") &&
                 Catch::Contains("\"sound_on_shot_share\": 0.5000,\n") &&
                 Catch::Contains("\"player_hue_share\": {\"blue\": 0.7500, \"green\": 1.0000}"));
}

TEST_CASE("the report measures how full the pages are, their sizes and pictures repeated") {
  // A live area of 100 x 100 with gutters of 10: two story pages.
  Book book;
  book.gutter = 10;
  book.geometry.live = {0, 0, 100, 100};
  auto panelAt = [](const std::string& id, Rect rect) {
    BookPanel placed;
    placed.panel = id;
    placed.rect = rect;
    return placed;
  };
  BookPage full;  // two rows: a big panel and a small one, then two equal ones
  full.kind = PageKind::kStory;
  full.rows.resize(2);
  full.rows[0].panels = {panelAt("p1", {0, 0, 60, 45}), panelAt("p2", {70, 0, 30, 45})};
  full.rows[1].panels = {panelAt("p3", {0, 55, 45, 45}), panelAt("p4", {55, 55, 45, 45})};
  BookPage last;  // one row of two equal panels, the top 45
  last.kind = PageKind::kStory;
  last.rows.resize(1);
  last.rows[0].panels = {panelAt("p5", {0, 0, 45, 45}), panelAt("p6", {55, 0, 45, 45})};
  book.pages = {full, last};
  PanelSet panels;
  for (const char* id : {"p1", "p2", "p3", "p4", "p5", "p6"}) {
    Panel panel;
    panel.id = id;
    panel.image = std::string(id) + ".png";
    panels.panels.push_back(panel);
  }
  panels.panels[4].image = "p4.png";  // the picture of the panel before it
  const pipeline::BookFigures figures =
      pipeline::measureBook(book, panels, testing::scratchDir("report-pages"), 6, {});
  CHECK(figures.storyPageFillLeast == Approx(1.0));
  CHECK(figures.lastPageFill == Approx(0.5));
  CHECK(figures.pagesWithTwoSizesShare == Approx(0.5));
  CHECK(figures.repeatedPictures == 1);
  const std::string json = pipeline::reportJson("green-lod1", book, figures);
  CHECK_THAT(json, Catch::Contains("\"story_page_fill_least\": 1.0000,\n") &&
                       Catch::Contains("\"last_page_fill\": 0.5000,\n") &&
                       Catch::Contains("\"pages_with_two_sizes_share\": 0.5000,\n") &&
                       Catch::Contains("\"repeated_pictures\": 1,\n"));
}

TEST_CASE("books of sessions on maps of both WADs tell their points of view's stories") {
  struct Case {
    const char* wad;
    const char* map;
    uint64_t seed;
  };
  const Case cases[] = {{world::kFreedoom2Path, "MAP07", 4}, {world::kFreedoom1Path, "E1M2", 3}};
  for (const Case& c : cases) {
    INFO(c.map);
    const fs::path dir = testing::scratchDir(std::string("story-") + c.map);
    const world::World world = world::loadWorld(c.wad, c.map);
    sim::Scenario scenario;
    scenario.map = c.map;
    scenario.seconds = 90;
    scenario.seed = c.seed;
    scenario.players = sim::defaultPlayers({"green", "blue"});
    const sim::SimulationResult result =
        sim::simulate(scenario, world, fs::path(c.wad).filename().string());
    writeSessionFile(result.session, dir / "session.xml");
    writeTruthFile(truthOf(result.truth, result.session.tickrate, result.session.playerIds()),
                   dir / "truth.xml");
    pipeline::BookRequest request;
    request.log = dir / "session.xml";
    request.wad = c.wad;
    request.formats = {"pdf"};
    request.report = true;
    request.truth = dir / "truth.xml";
    request.output = dir / "books";
    pipeline::makeBooks(request);
    for (const char* pov : {"green", "blue"}) {
      std::vector<std::string> reports;
      for (int level = 1; level <= 4; ++level) {
        const std::string book = std::string(pov) + "-lod" + std::to_string(level);
        reports.push_back(readWholeFile(dir / "books" / book / "report.json"));
      }
      for (size_t level = 1; level <= 4; ++level) {
        const std::string& report = reports[level - 1];
        INFO(pov << " level " << level << "\n" << report);
        CHECK(figure(report, "panels_with_no_entity") == 0);
        CHECK(figure(report, "speaker_in_picture_share") >= 0.97);
        // MAP07's players start in a narrow pit, where a camera cannot stand back from them.
        CHECK(figure(report, "balloon_over_foreground_share") <= 0.04);
        // Each kill is its shot and its fall; at most two frames more of the fight around it.
        CHECK(figure(report, "frames_per_shown_kill") <= 4.0);
        if (level < 4) CHECK(figure(report, "shown_at_next_level_share") >= 0.95);
        // Pictures a reader can read: the point of view big enough, no murky panel, every
        // kill seen with its shot, every shot heard, each player in its colour.
        CHECK(figure(report, "main_share_median") >= 0.15);
        CHECK(figure(report, "main_under_4_share") <= 0.10);
        CHECK(figure(report, "dark_panel_share") <= 0.02);
        CHECK(figure(report, "sound_on_shot_share") >= 0.9);
        CHECK(figure(report, "kills_with_shot_share") >= 0.9);
        CHECK(figure(report, pov) >= 0.15);  // of its pixels in its colour's hue
        // Pages a reader enjoys: full, the last at least half, never the same picture twice.
        CHECK(figure(report, "story_page_fill_least") >= 0.95);
        CHECK(figure(report, "last_page_fill") >= 0.5 - 1e-3);
        CHECK(figure(report, "repeated_pictures") == 0);
        if (level >= 3) CHECK(figure(report, "pages_with_two_sizes_share") >= 0.75);
      }
      // The detailed level shows the key beats; level 1 spans the story in two pages or fewer.
      const std::string& detailed = reports[3];
      INFO(pov << " level 4\n" << detailed);
      CHECK(figure(detailed, "shown") >= 0.9 * figure(detailed, "beats"));
      for (const char* kind : {"kill", "conversation"}) {
        const auto [beats, shown] = beatsOfKind(detailed, kind);
        CHECK(shown >= 0.9 * beats);
      }
      const std::string& highlights = reports[0];
      INFO(pov << " level 1\n" << highlights);
      CHECK(figure(highlights, "span_covered_share") >= 0.6);
      CHECK(figure(highlights, "pages") <= 3);  // the cover and two story pages
    }
  }
}
