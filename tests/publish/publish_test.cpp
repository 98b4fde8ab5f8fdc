// Publishing: the PDF, SVG, PNG, HTML and CBZ of a book of generated panels, checked with the
// tools a person would use (qpdf, poppler, rsvg-convert, xmllint, headless Chromium).
#include "publish/publish.h"

#include <zip.h>

#include <array>
#include <catch2/catch.hpp>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "core/atomic_file.h"
#include "core/hash.h"
#include "core/style_sheet.h"
#include "layout/layout.h"
#include "layout/synthetic_panels.h"
#include "support/test_paths.h"

namespace gamecomic {
namespace {

const std::filesystem::path kStyles = testing::sourceDir() / "styles";
const std::filesystem::path kTemplates = testing::sourceDir() / "templates" / "html";
constexpr int64_t kEpoch = 1767225600;  // 2026-01-01

using Shell = testing::CommandResult;

Shell shell(const std::string& command) { return testing::runCommand(command); }

std::string quoted(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

// The value of a "Name:   value" line of pdfinfo.
std::string field(const std::string& output, const std::string& name) {
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(name + ":", 0) != 0) continue;
    const size_t start = line.find_first_not_of(' ', name.size() + 1);
    return start == std::string::npos ? "" : line.substr(start);
  }
  return "(no " + name + ")";
}

std::string lower(std::string text) {
  for (auto& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

struct Published {
  std::filesystem::path root;
  std::filesystem::path bookDir;
  PanelSet panels;
  Book book;
  publish::PublishedBook result;
};

Published publishWith(const std::string& styleName, const std::string& scratch,
                      bool hostile = false, int lod = 2,
                      const std::vector<publish::LevelLink>& levels = {},
                      const std::string& levelName = "") {
  Published out;
  out.root = testing::scratchDir(scratch);
  out.panels = testing::makeSyntheticPanels(
      out.root / "panels",
      {.panels = 26, .scenes = 3, .hostileText = hostile, .levelName = levelName});
  out.panels.levelOfDetail = lod;
  const StyleSheet sheet = StyleSheet::load(styleName, {kStyles});
  out.book = layout::layoutBook(out.panels, layout::readLayoutStyle(sheet), 1);
  out.book.panelsFile = "panels/panels.xml";
  out.book.styleSheet = styleName;
  publish::PublishOptions options;
  options.outDir = out.root / "out";
  options.bookId = publish::bookIdFor(out.book);
  options.templatesDir = kTemplates;
  options.sourceDateEpoch = kEpoch;
  options.levels = levels;
  options.keywords = {"MAP01", "freedoom2.wad", "Green"};
  std::string warning;
  options.outputProfile = publish::srgbProfile(warning);
  out.result = publish::publishBook(out.book, out.panels, out.root / "panels",
                                    publish::readPublishStyle(sheet), options);
  publish::writeGallery({out.result}, publish::readPublishStyle(sheet), kTemplates, options.outDir);
  out.bookDir = options.outDir / options.bookId;
  return out;
}

// What a test's own publishing asks: these formats of the book `bookId` under root/out, on
// the test's date, with no progress bar.
publish::PublishOptions optionsFor(const std::filesystem::path& root, const std::string& bookId,
                                   std::vector<std::string> formats) {
  publish::PublishOptions options;
  options.formats = std::move(formats);
  options.outDir = root / "out";
  options.bookId = bookId;
  options.templatesDir = kTemplates;
  options.sourceDateEpoch = kEpoch;
  options.showProgress = false;
  return options;
}

// Each style's book is published once per test case, in a folder of the test case's own:
// ctest runs the test cases as parallel processes.
const Published& published(const std::string& style) {
  static std::map<std::string, Published> books;
  const std::string test = Catch::getResultCapture().getCurrentTestName();
  const std::string key = "publish-" + style + "-" + ContentHash().add(test).hex().substr(0, 8);
  auto found = books.find(key);
  if (found == books.end()) found = books.emplace(key, publishWith(style, key)).first;
  return found->second;
}

std::filesystem::path pdfOf(const Published& p) { return p.bookDir / (p.result.id + ".pdf"); }

std::string zipEntry(const std::filesystem::path& archivePath, const char* name) {
  int error = 0;
  zip_t* archive = zip_open(archivePath.c_str(), ZIP_RDONLY, &error);
  REQUIRE(archive);
  zip_stat_t info;
  REQUIRE(zip_stat(archive, name, 0, &info) == 0);
  std::string bytes(static_cast<size_t>(info.size), '\0');
  zip_file_t* file = zip_fopen(archive, name, 0);
  REQUIRE(file);
  REQUIRE(zip_fread(file, bytes.data(), info.size) == static_cast<zip_int64_t>(info.size));
  zip_fclose(file);
  zip_close(archive);
  return bytes;
}

// Width and height from a PNG's header.
std::pair<int, int> pngSize(const std::filesystem::path& path) {
  const std::string bytes = readWholeFile(path);
  REQUIRE(bytes.size() > 24);
  auto word = [&](size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) |
           (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) |
           static_cast<unsigned char>(bytes[at + 3]);
  };
  return {word(16), word(20)};
}

const std::vector<std::string> kShippedStyles = {"classic", "a4", "web", "manga", "pod"};

}  // namespace

TEST_CASE("the PDF of every shipped style passes qpdf --check") {
  for (const auto& style : kShippedStyles) {
    INFO(style);
    const Shell check = shell("qpdf --check " + quoted(pdfOf(published(style))));
    INFO(check.output);
    CHECK(check.status == 0);
    CHECK(check.output.find("No syntax or stream encoding errors found") != std::string::npos);
  }
}

TEST_CASE("pdfinfo shows the page count, the title and the print boxes") {
  const Published& p = published("classic");
  const Shell info = shell("pdfinfo -box " + quoted(pdfOf(p)));
  INFO(info.output);
  REQUIRE(info.status == 0);
  CHECK(field(info.output, "Pages") == std::to_string(p.book.pages.size()));
  CHECK(field(info.output, "Title") == "Green in MAP01");
  CHECK(field(info.output, "Author") == "GameComic");
  CHECK(field(info.output, "CreationDate") == "Thu Jan  1 00:00:00 2026 UTC");
  // 6.625 x 10.25 in with 0.125 in bleed and 0.25 in slug: media 531 x 792 pt.
  CHECK(field(info.output, "MediaBox") == "0.00     0.00   531.00   792.00");
  CHECK(field(info.output, "TrimBox") == "27.00    27.00   504.00   765.00");
  CHECK(field(info.output, "BleedBox") == "18.00    18.00   513.00   774.00");
}

TEST_CASE("the PDF's dates are in the D: form, its keywords name the session, its colours sRGB") {
  const Published& p = published("classic");
  const Shell info = shell("pdfinfo " + quoted(pdfOf(p)));
  CHECK(field(info.output, "Keywords") == "comic, game, session, MAP01, freedoom2.wad, Green");
  const Shell objects = shell("qpdf --qdf --object-streams=disable " + quoted(pdfOf(p)) + " -");
  REQUIRE(objects.status == 0);
  CHECK(objects.output.find("/CreationDate (D:20260101000000Z)") != std::string::npos);
  CHECK(objects.output.find("/ModDate (D:20260101000000Z)") != std::string::npos);
  CHECK(objects.output.find("/OutputIntents [") != std::string::npos);
  CHECK(objects.output.find("/OutputConditionIdentifier (sRGB IEC61966-2.1)") != std::string::npos);
  // The profile itself, as the ICC header says: an RGB display profile.
  CHECK(objects.output.find("mntrRGB XYZ ") != std::string::npos);
}

// The four numbers of a "Page    N Name:  llx lly urx ury" line of `pdfinfo -box -f -l`.
std::vector<double> pageBox(const std::string& output, int page, const std::string& name) {
  std::istringstream lines(output);
  const std::string prefix =
      "Page " + std::string(page < 10 ? "   " : "  ") + std::to_string(page) + " " + name + ":";
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(prefix, 0) != 0) continue;
    std::istringstream numbers(line.substr(prefix.size()));
    std::vector<double> box;
    for (double value; numbers >> value;) box.push_back(value);
    return box;
  }
  return {};
}

TEST_CASE("a pod book is a print-on-demand interior and a cover spread") {
  const Published& p = published("pod");
  const Shell info = shell("pdfinfo " + quoted(pdfOf(p)));
  const int pages = std::stoi(field(info.output, "Pages"));
  CHECK(pages % 4 == 0);
  CHECK(pages > 1);
  const Shell boxes =
      shell("pdfinfo -box -f 1 -l " + std::to_string(pages) + " " + quoted(pdfOf(p)));
  INFO(boxes.output);
  for (int page = 1; page <= pages; ++page) {
    // Trim plus the outside bleed: 477 + 9 by 738 + 2 x 9; the trim away from the spine.
    CHECK(pageBox(boxes.output, page, "MediaBox") == std::vector<double>{0, 0, 486, 756});
    const double left = page % 2 == 1 ? 0 : 9;  // a right-hand page, then a left-hand one
    CHECK(pageBox(boxes.output, page, "TrimBox") == std::vector<double>{left, 9, left + 477, 747});
  }
  // The interior starts with the story; an end page and blank pages pad it.
  const Shell first = shell("pdftotext -f 1 -l 1 " + quoted(pdfOf(p)) + " -");
  CHECK(first.output.find("GREEN IN") == std::string::npos);
  const int story = static_cast<int>(
      std::count_if(p.book.pages.begin(), p.book.pages.end(),
                    [](const BookPage& page) { return page.kind == PageKind::kStory; }));
  // A paperback's 24 pages at least: the cast, the end page, then blank pages.
  CHECK(pages == std::max(24, (story + 3) / 4 * 4));
  const Shell text = shell("pdftotext " + quoted(pdfOf(p)) + " -");
  CHECK(lower(text.output).find("the end") != std::string::npos);
  const Shell cast = shell("pdftotext -f " + std::to_string(story + 1) + " -l " +
                           std::to_string(story + 1) + " " + quoted(pdfOf(p)) + " -");
  const std::string castWords = lower(cast.output);
  CHECK(castWords.find("the cast") != std::string::npos);
  for (const char* name : {"green", "blue", "imp", "demon"}) {
    INFO(name);
    CHECK(castWords.find(name) != std::string::npos);
  }
  // Green, whose book it is, comes first.
  CHECK(castWords.find("green") < castWords.find("blue"));

  const std::filesystem::path cover = p.bookDir / (p.result.id + "-cover.pdf");
  REQUIRE(std::filesystem::exists(cover));
  CHECK(shell("qpdf --check " + quoted(cover)).status == 0);
  const Shell spread = shell("pdfinfo -box " + quoted(cover));
  INFO(spread.output);
  CHECK(field(spread.output, "Pages") == "1");
  const double spine = pages * 0.002252 * 72;
  std::istringstream media(field(spread.output, "MediaBox"));
  std::vector<double> box;
  for (double value; media >> value;) box.push_back(value);
  REQUIRE(box.size() == 4);
  CHECK(box[2] == Approx(2 * 477 + spine + 2 * 9).margin(0.01));
  CHECK(box[3] == Approx(738 + 2 * 9).margin(0.01));
  const Shell back = shell("pdftotext " + quoted(cover) + " -");
  CHECK(back.output.find("Green's story in MAP01, the short telling.") !=
        std::string::npos);  // the summary on the back
  // Two pictures: the front's art and the back's, of another moment.
  const Shell images = shell("pdfimages -list " + quoted(cover));
  INFO(images.output);
  CHECK(std::count(images.output.begin(), images.output.end(), '\n') == 2 + 2);
  REQUIRE(p.book.pages.front().art.size() == 2);
  CHECK(p.book.pages.front().art[0].panel != p.book.pages.front().art[1].panel);
  // The gallery links the cover spread beside the interior.
  const std::string index = readWholeFile(p.root / "out" / "index.html");
  CHECK(index.find("href=\"" + p.result.id + "/" + p.result.id + "-cover.pdf\"") !=
        std::string::npos);
}

TEST_CASE("the back cover names each place of the story once") {
  const std::filesystem::path root = testing::scratchDir("publish-back-places");
  // Five scenes in four places: the courtyard twice.
  const PanelSet panels =
      testing::makeSyntheticPanels(root / "panels", {.panels = 12, .scenes = 5});
  const StyleSheet sheet = StyleSheet::load("pod", {kStyles});
  Book book = layout::layoutBook(panels, layout::readLayoutStyle(sheet), 1);
  book.panelsFile = "panels/panels.xml";
  publish::PublishOptions options = optionsFor(root, "places", {"pdf"});
  std::string warning;
  options.outputProfile = publish::srgbProfile(warning);
  publish::publishBook(book, panels, root / "panels", publish::readPublishStyle(sheet), options);
  const Shell back = shell("pdftotext " + quoted(root / "out/places/places-cover.pdf") + " -");
  std::string words;
  std::istringstream in(back.output);
  for (std::string word; in >> word;) words += " " + word;
  INFO(words);
  const size_t first = words.find("courtyard");
  REQUIRE(first != std::string::npos);
  CHECK(words.find("courtyard", first + 1) == std::string::npos);
  CHECK(words.find("armory") != std::string::npos);
}

TEST_CASE("pod's interior and cover are PDF/X-4 with a CMYK printer's output intent") {
  const Published& p = published("pod");
  const std::filesystem::path cover = p.bookDir / (p.result.id + "-cover.pdf");
  for (const std::filesystem::path& file : {pdfOf(p), cover}) {
    INFO(file);
    CHECK(field(shell("pdfinfo " + quoted(file)).output, "PDF version") == "1.6");
    const Shell objects = shell("qpdf --qdf --object-streams=disable " + quoted(file) + " -");
    REQUIRE(objects.status == 0);
    const std::string& qdf = objects.output;
    CHECK(qdf.find("/GTS_PDFXVersion (PDF/X-4)") != std::string::npos);
    CHECK(qdf.find("/Trapped /False") != std::string::npos);
    CHECK(qdf.find("<pdfxid:GTS_PDFXVersion>PDF/X-4</pdfxid:GTS_PDFXVersion>") !=
          std::string::npos);
    CHECK(qdf.find("/OutputConditionIdentifier (CGATS TR 001)") != std::string::npos);
    // The intent's profile, as its ICC header says: an output (printer) profile of CMYK.
    CHECK(qdf.find("prtrCMYKLab ") != std::string::npos);
    // Every RGB colour is defined: no device RGB left, and a default RGB space where drawn.
    CHECK(qdf.find("/DeviceRGB") == std::string::npos);
    CHECK(qdf.find("/DefaultRGB") != std::string::npos);
    // Ghostscript converts it to a CMYK PDF/X without a word.
    const std::filesystem::path converted = p.root / "gs-x.pdf";
    const Shell gs = shell(
        "gs -q -dPDFX -dBATCH -dNOPAUSE -dNOSAFER -sDEVICE=pdfwrite -sColorConversionStrategy=CMYK "
        "-sProcessColorModel=DeviceCMYK -sOutputFile=" +
        quoted(converted) + " " + quoted(file) + " 2>&1");
    CHECK(gs.status == 0);
    CHECK(gs.output.empty());
  }
  // The cover draws nothing transparent: no soft mask, no alpha below 1, no transparency group.
  const Shell objects = shell("qpdf --qdf --object-streams=disable " + quoted(cover) + " -");
  CHECK(objects.output.find("/SMask") == std::string::npos);
  CHECK(objects.output.find("/Group") == std::string::npos);
  std::istringstream lines(objects.output);
  int alphas = 0;
  for (std::string line; std::getline(lines, line);) {
    for (const char* key : {"/ca ", "/CA "}) {
      const size_t alpha = line.find(key);
      if (alpha == std::string::npos) continue;
      INFO(line);
      ++alphas;
      CHECK(std::stod(line.substr(alpha + 4)) == 1);
    }
  }
  CHECK(alphas <= 2);  // at most Cairo's one opaque graphics state
}

// The words of a PDF with their boxes, as pdftotext -bbox gives them: page, xMin, yMin, xMax,
// yMax in points.
struct PdfWord {
  int page = 0;
  double xMin = 0, yMin = 0, xMax = 0, yMax = 0;
  std::string text;
};
std::vector<PdfWord> pdfWords(const std::filesystem::path& pdf) {
  // Into a file: blank pages make pdftotext say so on stderr, between the words.
  const std::filesystem::path html = pdf.string() + ".words.html";
  REQUIRE(shell("pdftotext -bbox " + quoted(pdf) + " " + quoted(html)).status == 0);
  std::vector<PdfWord> words;
  int page = 0;
  std::istringstream lines(readWholeFile(html));
  for (std::string line; std::getline(lines, line);) {
    if (line.find("<page ") != std::string::npos) ++page;
    if (line.find("<word ") == std::string::npos) continue;
    PdfWord word;
    word.page = page;
    auto number = [&](const std::string& key) {
      const size_t at = line.find(key + "=\"");
      return std::stod(line.substr(at + key.size() + 2));
    };
    word.xMin = number("xMin");
    word.yMin = number("yMin");
    word.xMax = number("xMax");
    word.yMax = number("yMax");
    word.text = line.substr(line.find('>') + 1);
    words.push_back(word);
  }
  return words;
}

TEST_CASE("pod keeps every word out of the 0.5 in next to the trim and the barcode's corner") {
  const Published& p = published("pod");
  const std::string pages = field(shell("pdfinfo " + quoted(pdfOf(p))).output, "Pages");
  const Shell boxes = shell("pdfinfo -box -f 1 -l " + pages + " " + quoted(pdfOf(p)));
  const std::vector<PdfWord> words = pdfWords(pdfOf(p));
  REQUIRE(!words.empty());
  bool folio = false;
  for (const PdfWord& word : words) {
    INFO("page " << word.page << ": " << word.text);
    // The trim box in pdftotext's coordinates (y down from the media box's top).
    const std::vector<double> trim = pageBox(boxes.output, word.page, "TrimBox");
    const std::vector<double> media = pageBox(boxes.output, word.page, "MediaBox");
    REQUIRE(trim.size() == 4);
    const double top = media[3] - trim[3], bottom = media[3] - trim[1];
    CHECK(word.xMin >= trim[0] + 36 - 0.5);
    CHECK(word.xMax <= trim[2] - 36 + 0.5);
    CHECK(word.yMin >= top + 36 - 0.5);
    CHECK(word.yMax <= bottom - 36 + 0.5);
    if (word.text.find(std::to_string(word.page)) == 0 && word.yMin > bottom - 72) folio = true;
  }
  CHECK(folio);  // the folios are there, only further in

  // The back cover keeps its lower outside corner clear for the barcode: 2 x 1.2 in inside the
  // live area (the back is the left half, after 9 pt of bleed).
  const Rect live = p.book.geometry.live;
  const Rect barcode{9 + live.right() - 144, 9 + live.bottom() - 86.4, 144, 86.4};
  const std::vector<PdfWord> back = pdfWords(p.bookDir / (p.result.id + "-cover.pdf"));
  REQUIRE(!back.empty());
  for (const PdfWord& word : back) {
    INFO(word.text << " at " << word.xMin << ", " << word.yMin);
    CHECK((word.xMax <= barcode.x || word.xMin >= barcode.right() || word.yMax <= barcode.y ||
           word.yMin >= barcode.bottom()));
  }
}

TEST_CASE("every font in the PDF is embedded") {
  for (const auto& style : kShippedStyles) {
    const Shell fonts = shell("pdffonts " + quoted(pdfOf(published(style))));
    INFO(style << "\n" << fonts.output);
    REQUIRE(fonts.status == 0);
    std::istringstream lines(fonts.output);
    std::string line;
    int count = 0;
    for (int skip = 0; skip < 2 && std::getline(lines, line); ++skip) {
    }
    while (std::getline(lines, line)) {
      std::istringstream words(line);
      std::vector<std::string> columns;
      for (std::string word; words >> word;) columns.push_back(word);
      if (columns.size() < 6) continue;
      CHECK(columns[columns.size() - 5] == "yes");  // emb
      ++count;
    }
    CHECK(count >= 1);
    CHECK(lower(fonts.output).find("comicneue") != std::string::npos);
  }
}

TEST_CASE("the PDF's text holds every balloon's words") {
  const Published& p = published("classic");
  const Shell text = shell("pdftotext " + quoted(pdfOf(p)) + " -");
  REQUIRE(text.status == 0);
  const std::string found = lower(text.output);
  // pdftotext keeps the letterer's line breaks: compare word by word.
  int words = 0;
  for (const auto& panel : p.panels.panels) {
    for (const auto& balloon : panel.balloons) {
      std::istringstream in(lower(balloon.text));
      for (std::string word; in >> word;) {
        while (!word.empty() && std::ispunct(static_cast<unsigned char>(word.back())))
          word.pop_back();
        if (word.empty()) continue;
        INFO(word);
        CHECK(found.find(word) != std::string::npos);
        ++words;
      }
    }
  }
  CHECK(words > 20);
  CHECK(found.find("green in map01") != std::string::npos);  // the title page's real text
}

TEST_CASE("a word too wide for its balloon is drawn in smaller letters, never cut") {
  const auto root = testing::scratchDir("publish-long-word");
  PanelSet panels = testing::makeSyntheticPanels(root / "panels", {.panels = 26, .scenes = 3});
  Panel* speaking = nullptr;
  for (Panel& panel : panels.panels) {
    for (Balloon& balloon : panel.balloons) {
      if (balloon.kind == BalloonKind::kCaption || balloon.kind == BalloonKind::kSound || speaking)
        continue;
      balloon.text = "Unbelievably lucky!";
      balloon.kind = BalloonKind::kSpeech;
      balloon.fontSize = 33;    // the classic style's size: "UNBELIEVABLY" is about 235 pixels wide
      balloon.box.width = 257;  // and the text inside this box about 190
      balloon.box.height = 200;
      speaking = &panel;
    }
  }
  REQUIRE(speaking);
  const StyleSheet sheet = StyleSheet::load("classic", {kStyles});
  Book book = layout::layoutBook(panels, layout::readLayoutStyle(sheet), 1);
  book.panelsFile = "panels/panels.xml";
  publish::PublishOptions options;
  options.formats = {"pdf"};
  options.outDir = root / "out";
  options.bookId = "long-word";
  options.templatesDir = kTemplates;
  options.sourceDateEpoch = kEpoch;
  const publish::PublishedBook done = publish::publishBook(
      book, panels, root / "panels", publish::readPublishStyle(sheet), options);
  const Shell text =
      shell("pdftotext " + quoted(options.outDir / "long-word" / "long-word.pdf") + " -");
  REQUIRE(text.status == 0);
  CHECK(lower(text.output).find("unbelievably") != std::string::npos);
  // It fits once smaller: no warning for it.
  for (const std::string& warning : done.warnings) {
    INFO(warning);
    CHECK(warning.find("Unbelievably") == std::string::npos);
  }
}

TEST_CASE("a caption that does not fit its box even in the smallest letters is a warning") {
  const auto root = testing::scratchDir("publish-overfull-caption");
  PanelSet panels = testing::makeSyntheticPanels(root / "panels", {.panels = 6, .scenes = 1});
  Balloon& caption = panels.panels[0].balloons.front();
  caption.kind = BalloonKind::kCaption;
  caption.speaker.clear();
  caption.text.clear();
  for (int i = 0; i < 150; ++i) caption.text += (i ? " " : "") + std::string("word");
  caption.box = Rect{10, 10, 200, 60};  // as the letterer sized it for a few words, edited after
  const StyleSheet sheet = StyleSheet::load("classic", {kStyles});
  Book book = layout::layoutBook(panels, layout::readLayoutStyle(sheet), 1);
  book.panelsFile = "panels/panels.xml";
  const publish::PublishOptions options = optionsFor(root, "overfull", {"pdf", "png"});
  const publish::PublishedBook done = publish::publishBook(
      book, panels, root / "panels", publish::readPublishStyle(sheet), options);
  int warned = 0;
  for (const std::string& warning : done.warnings) {
    if (warning.find("do not fit their balloon") == std::string::npos) continue;
    ++warned;
    CHECK(warning.find("\"word word word word word word\u2026\" (150 words)") != std::string::npos);
  }
  CHECK(warned == 1);  // once, though two formats drew it
}

TEST_CASE("the PDF has an outline entry per scene and page labels") {
  const Published& p = published("classic");
  const Shell outline = shell("qpdf --json=2 --json-key=outlines " + quoted(pdfOf(p)));
  REQUIRE(outline.status == 0);
  for (const auto& scene : p.panels.scenes) {
    CHECK(outline.output.find("\"title\": \"" + scene.title + "\"") != std::string::npos);
  }
  const Shell labels = shell("qpdf --json=2 --json-key=pagelabels " + quoted(pdfOf(p)));
  INFO(labels.output);
  CHECK(labels.output.find("\"/P\": \"u:Cover\"") != std::string::npos);
  CHECK(labels.output.find("\"/S\": \"/D\"") != std::string::npos);
}

TEST_CASE("a right-to-left book says so to PDF viewers and comic readers") {
  const Published& p = published("manga");
  const Shell root = shell("qpdf --show-object=trailer " + quoted(pdfOf(p)) +
                           " && qpdf --json=2 --json-key=qpdf " + quoted(pdfOf(p)));
  CHECK(root.output.find("/R2L") != std::string::npos);
}

TEST_CASE("the same book gives the same PDF, CBZ and HTML bytes") {
  const Published& first = published("classic");
  const Published second = publishWith("classic", "publish-classic-again");
  REQUIRE(first.result.files == second.result.files);
  int compared = 0;
  for (const auto& file : first.result.files) {
    const auto extension = std::filesystem::path(file).extension();
    if (extension != ".pdf" && extension != ".cbz" && extension != ".html" && extension != ".png")
      continue;
    INFO(file);
    CHECK(readWholeFile(first.root / "out" / file) == readWholeFile(second.root / "out" / file));
    ++compared;
  }
  CHECK(compared > 10);
}

TEST_CASE("the SVG pages hold every balloon's words as text over the drawn letters") {
  for (const auto& style : {"classic", "manga"}) {
    const Published& p = published(style);
    std::string found;  // the text of every <text> element of every page
    int lines = 0;
    for (const auto& entry : std::filesystem::directory_iterator(p.bookDir / "svg")) {
      const std::string svg = readWholeFile(entry.path());
      for (size_t at = svg.find("<text "); at != std::string::npos; at = svg.find("<text ", at)) {
        const size_t open = svg.find('>', at), close = svg.find("</text>", at);
        REQUIRE(open < close);
        const std::string element = svg.substr(at, open - at);
        CHECK(element.find("font-family=\"") != std::string::npos);  // in the book's fonts
        CHECK(element.find("textLength=\"") != std::string::npos);   // as wide as drawn
        found += lower(svg.substr(open + 1, close - open - 1)) + " ";
        ++lines;
        at = close;
      }
      // Transparent over the outlines: the page looks the same with or without the fonts.
      if (svg.find("<text ") != std::string::npos)
        CHECK(svg.find("<g id=\"lettering\" fill=\"#000\" fill-opacity=\"0\">") !=
              std::string::npos);
    }
    INFO(style << ": " << found);
    CHECK(lines > 10);
    int words = 0;
    for (const auto& panel : p.panels.panels) {
      for (const auto& balloon : panel.balloons) {
        std::istringstream in(lower(balloon.text));
        for (std::string word; in >> word;) {
          INFO(word);
          CHECK(found.find(word) != std::string::npos);
          ++words;
        }
      }
    }
    CHECK(words > 20);
  }
}

TEST_CASE("every SVG page renders with rsvg-convert") {
  for (const auto& style : {"classic", "manga"}) {
    const Published& p = published(style);
    int pages = 0;
    for (const auto& entry : std::filesystem::directory_iterator(p.bookDir / "svg")) {
      const auto out = p.root / (entry.path().stem().string() + "-svg.png");
      const Shell render = shell("rsvg-convert -o " + quoted(out) + " " + quoted(entry.path()));
      INFO(entry.path() << "\n" << render.output);
      CHECK(render.status == 0);
      CHECK(std::filesystem::file_size(out) > 1000);
      ++pages;
    }
    CHECK(pages == static_cast<int>(p.book.pages.size()));
  }
}

TEST_CASE("the PNG pages have the page size at the style's resolution") {
  const Published& p = published("web");
  CHECK(pngSize(p.bookDir / "png" / "0002.png") ==
        std::pair<int, int>{1600, 2400});  // 800 x 1200 px at 2x
}

TEST_CASE("Calibre reads the CBZ's title, series and number, author and tags") {
  REQUIRE(shell("command -v ebook-meta").status == 0);
  const Published& p = published("classic");
  const Shell meta = shell("ebook-meta " + quoted(p.bookDir / (p.result.id + ".cbz")));
  INFO(meta.output);
  REQUIRE(meta.status == 0);
  CHECK(meta.output.find("Series              : MAP01: Green #2") != std::string::npos);
  CHECK(meta.output.find("Title               : Green in MAP01\n") != std::string::npos);
  CHECK(meta.output.find("Author(s)           : GameComic\n") != std::string::npos);
  CHECK(meta.output.find("Tags                : GameComic, MAP01") != std::string::npos);
  CHECK(meta.output.find("Comments            : Green") != std::string::npos);
}

TEST_CASE("the CBZ lists its pages in order, stored, with a ComicInfo.xml the schema accepts") {
  for (const auto& style : kShippedStyles) {
    INFO(style);
    const Published& p = published(style);
    const auto cbz = p.bookDir / (p.result.id + ".cbz");
    int error = 0;
    zip_t* archive = zip_open(cbz.c_str(), ZIP_RDONLY, &error);
    REQUIRE(archive);
    const zip_int64_t entries = zip_get_num_entries(archive, 0);
    // Every page but the blank pages that pad a printed book.
    const auto screenPages =
        std::count_if(p.book.pages.begin(), p.book.pages.end(),
                      [](const BookPage& b) { return b.kind != PageKind::kBlank; });
    REQUIRE(entries == static_cast<zip_int64_t>(screenPages + 1));
    for (zip_int64_t i = 0; i + 1 < entries; ++i) {
      zip_stat_t stat;
      REQUIRE(zip_stat_index(archive, static_cast<zip_uint64_t>(i), 0, &stat) == 0);
      char expected[32];
      std::snprintf(expected, sizeof expected, "%04lld.jpg", static_cast<long long>(i + 1));
      CHECK(std::string(stat.name) == expected);
      CHECK(stat.comp_method == ZIP_CM_STORE);
    }
    // The ComicBookInfo that Calibre and ComicRack read, in the archive's comment.
    int length = 0;
    const char* comment = zip_get_archive_comment(archive, &length, ZIP_FL_ENC_RAW);
    REQUIRE(comment);
    const std::string info(comment, static_cast<size_t>(length));
    CHECK(info.find("\"ComicBookInfo/1.0\": {\"series\": \"MAP01: Green\"") != std::string::npos);
    CHECK(info.find("\"issue\": 2") != std::string::npos);
    zip_close(archive);
    // Pages are JPEG, one channel for a gray book.
    const std::string first = zipEntry(cbz, "0001.jpg");
    REQUIRE(first.size() > 200);
    CHECK(static_cast<unsigned char>(first[0]) == 0xFF);
    CHECK(static_cast<unsigned char>(first[1]) == 0xD8);
    const size_t frame = first.find("\xFF\xC0");
    REQUIRE(frame != std::string::npos);
    CHECK(static_cast<int>(first[frame + 9]) == (style == "manga" ? 1 : 3));
    const std::string xml = zipEntry(cbz, "ComicInfo.xml");
    const auto extracted = p.root / "ComicInfo.xml";
    writeFileAtomically(extracted, xml);
    const Shell valid = shell("xmllint --noout --schema " +
                              quoted(testing::sourceDir() / "tests/publish/comicinfo.xsd") + " " +
                              quoted(extracted));
    INFO(xml << "\n" << valid.output);
    CHECK(valid.status == 0);
    CHECK(xml.find("<Page Image=\"0\" Type=\"FrontCover\"") != std::string::npos);
    CHECK(xml.find("<PageCount>" + std::to_string(screenPages) + "</PageCount>") !=
          std::string::npos);
    CHECK(xml.find("<Series>MAP01: Green</Series>") != std::string::npos);
    CHECK(xml.find("<AgeRating>Teen</AgeRating>") != std::string::npos);
    CHECK(xml.find(style == "manga" ? "<Manga>YesAndRightToLeft</Manga>" : "<Manga>No</Manga>") !=
          std::string::npos);
  }
}

TEST_CASE("the cover names the point of view and the level, and the telling for a reader") {
  const Published p =
      publishWith("classic", "publish-level-name", false, 2, {}, "Hydroelectric Plant");
  const Shell cover = shell("pdftotext -f 1 -l 1 " + quoted(pdfOf(p)) + " -");
  INFO(cover.output);
  REQUIRE(cover.status == 0);
  // The title as it is set, two lines or one; the words under the art.
  std::string words;
  std::istringstream in(cover.output);
  for (std::string word; in >> word;) words += (words.empty() ? "" : " ") + word;
  CHECK(lower(words) ==
        "green in the hydroelectric plant the short telling played on 14 march 2026");
  for (const char* absent : {".xml", "MAP01", "map01", "SCENES", "SESSION", "level 2"})
    CHECK(cover.output.find(absent) == std::string::npos);
  // Its title is the book's everywhere: the PDF, the comic library's metadata, the gallery.
  const Shell info = shell("pdfinfo " + quoted(pdfOf(p)));
  CHECK(field(info.output, "Title") == "Green in the Hydroelectric Plant");
  const std::string xml = zipEntry(p.bookDir / (p.result.id + ".cbz"), "ComicInfo.xml");
  CHECK(xml.find("<Title>Green in the Hydroelectric Plant</Title>") != std::string::npos);
  CHECK(xml.find("<Series>Hydroelectric Plant: Green</Series>") != std::string::npos);
  CHECK(
      xml.find("<Summary>Green's story in the Hydroelectric Plant, the short telling.</Summary>") !=
      std::string::npos);
  const std::string gallery = readWholeFile(p.root / "out" / "index.html");
  CHECK(gallery.find(">Green in the Hydroelectric Plant</a></h3>") != std::string::npos);
  CHECK(gallery.find("The short telling (level 2 of 4)") != std::string::npos);
}

TEST_CASE("a cover whose WAD names no level names the map") {
  const Shell cover = shell("pdftotext -f 1 -l 1 " + quoted(pdfOf(published("classic"))) + " -");
  INFO(cover.output);
  CHECK(cover.output.find("Green in MAP01") != std::string::npos);
  CHECK(cover.output.find("The short telling") != std::string::npos);
  CHECK(cover.output.find(".xml") == std::string::npos);
}

TEST_CASE("the test schema refuses ComicInfo elements out of order") {
  REQUIRE(shell("command -v xmllint").status == 0);  // a refusal must be the schema's
  const auto dir = testing::scratchDir("comicinfo-order");
  writeFileAtomically(
      dir / "bad.xml",
      "<?xml version=\"1.0\"?>\n<ComicInfo><Series>s</Series><Title>t</Title></ComicInfo>\n");
  const Shell valid = shell("xmllint --noout --schema " +
                            quoted(testing::sourceDir() / "tests/publish/comicinfo.xsd") + " " +
                            quoted(dir / "bad.xml"));
  CHECK(valid.status != 0);
  CHECK(valid.output.find("Title") != std::string::npos);  // it names the element out of order
}

TEST_CASE(
    "the HTML reader loads in Chromium with no errors, alt on every image, and arrow keys turn "
    "pages") {
  REQUIRE(shell("command -v chromium").status == 0);
  REQUIRE(shell("command -v node").status == 0);
  const std::string script = quoted(testing::sourceDir() / "tests/publish/check_reader.js");
  for (const auto& [style, forward, backward] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"classic", "ArrowRight", "ArrowLeft"}, {"manga", "ArrowLeft", "ArrowRight"}}) {
    const Published& p = published(style);
    const auto page = p.bookDir / "reader" / "0002.html";
    // A desktop's screen, where the page view opens and its way on shows without scrolling.
    const Shell run = shell("VIEWPORT=1280x900 node " + script + " chromium 'file://" +
                            page.string() + "' " + forward + " " + backward);
    INFO(style << "\n" << run.output);
    REQUIRE(run.status == 0);
    CHECK(run.output.find("error:") == std::string::npos);
    CHECK(run.output.find("image-without-") == std::string::npos);
    CHECK(run.output.find("broken-image") == std::string::npos);
    CHECK(run.output.find("images: 0\n") == std::string::npos);
    // Every word of the page's balloons and captions is live text over the art, in the
    // book's font, shipped with the gallery.
    const size_t at = run.output.find("lettering: ");
    REQUIRE(at != std::string::npos);
    const std::string lettering = lower(run.output.substr(at, run.output.find('\n', at) - at));
    std::map<std::string, const Panel*> byId;
    for (const Panel& panel : p.panels.panels) byId[panel.id] = &panel;
    int words = 0;
    for (const BookRow& row : p.book.pages[1].rows) {
      for (const BookPanel& placed : row.panels) {
        for (const Balloon& balloon : byId.at(placed.panel)->balloons) {
          if (balloon.kind == BalloonKind::kSound) continue;  // drawn as part of the art
          std::istringstream in(lower(balloon.text));
          for (std::string word; in >> word; ++words) {
            INFO(word);
            CHECK(lettering.find(word) != std::string::npos);
          }
        }
      }
    }
    CHECK(words > 3);
    CHECK(run.output.find("lettering-font: loaded") != std::string::npos);
    CHECK(run.output.find("way-on: visible") != std::string::npos);
    CHECK(run.output.find("panel-buttons: none") != std::string::npos);
    CHECK(run.output.find("at: file://" + page.string() + "\n") != std::string::npos);
    CHECK(run.output.find("after " + forward + ": file://" +
                          (p.bookDir / "reader" / "0003.html").string()) != std::string::npos);
    CHECK(run.output.find("after " + backward + ": file://" +
                          (p.bookDir / "reader" / "0001.html").string()) != std::string::npos);
  }
}

TEST_CASE("the guided view on a phone shows one panel at a time and moves across pages") {
  const Published& p = published("classic");
  const std::string script = quoted(testing::sourceDir() / "tests/publish/check_reader.js");
  const auto reader = p.bookDir / "reader";
  std::vector<std::string> ids;  // the panels of page 2, in reading order
  for (const BookRow& row : p.book.pages[1].rows)
    for (const BookPanel& placed : row.panels) ids.push_back(placed.panel);
  REQUIRE(ids.size() > 2);
  const std::string page = "file://" + (reader / "0002.html").string();
  const auto run = [&](const std::string& url, const std::string& keys,
                       const std::string& env = "") {
    const Shell result =
        shell("VIEWPORT=375x812 " + env + " node " + script + " chromium '" + url + "' " + keys);
    INFO(url << "\n" << result.output);
    CHECK(result.status == 0);
    CHECK(result.output.find("error:") == std::string::npos);
    return result.output;
  };
  // It opens at the first panel, or the one named; space and the arrows go panel by panel, or
  // a screenful at a time through a panel whose lettering would be too small fitted whole.
  const std::string first = run(page + "?view=guided", "ArrowRight \" \" ArrowLeft");
  CHECK(first.find("at: " + page + "?view=guided#" + ids[0]) != std::string::npos);
  CHECK(first.find("shown-picture: 0002-01-3x.jpg") != std::string::npos);  // enlarged: the finest
  for (const std::string key : {"ArrowRight", " "}) {
    const size_t at = first.find("after " + key + ": " + page + "?view=guided#");
    REQUIRE(at != std::string::npos);
    const std::string shown = first.substr(first.find('#', at) + 1);
    CHECK((shown.rfind(ids[0] + "\n", 0) == 0 || shown.rfind(ids[1] + "\n", 0) == 0));
  }
  CHECK(first.find("after ArrowLeft: file://" + (reader / "0001.html").string() +
                   "?view=guided#cover") != std::string::npos);
  // Past the page's last panel (#last: its last screenful), the next page's first.
  // A malformed address opens at the first panel, no script stopped.
  const std::string malformed = run(page + "?view=guided#%", "");
  CHECK(malformed.find("at: " + page + "?view=guided#" + ids[0]) != std::string::npos);
  const std::string last = run(page + "?view=guided#last", "ArrowRight");
  CHECK(last.find("at: " + page + "?view=guided#" + ids.back()) != std::string::npos);
  CHECK(last.find("after ArrowRight: file://" + (reader / "0003.html").string() +
                  "?view=guided#") != std::string::npos);
  // Opened with no view asked, on a phone at 3x, the page is read panel by panel, its words at
  // 16 px at least; the buttons move on and back, and the switch leads to the whole page.
  const std::string phone =
      run(page, "", "VIEWPORT=375x812x3 CLICKS='.guide-on;.guide-back;.view-switch'");
  CHECK(phone.find("at: " + page + "?view=guided#" + ids[0]) != std::string::npos);
  CHECK(phone.find("panel-buttons: shown") != std::string::npos);
  {
    const size_t at = phone.find("lettering-px: ");
    REQUIRE(at != std::string::npos);
    CHECK(std::stod(phone.substr(at + 14)) >= 16);
    const size_t on = phone.find("after click .guide-on: " + page + "?view=guided#");
    REQUIRE(on != std::string::npos);
    const std::string shown = phone.substr(phone.find('#', on) + 1);
    CHECK((shown.rfind(ids[0] + "\n", 0) == 0 || shown.rfind(ids[1] + "\n", 0) == 0));
  }
  CHECK(phone.find("after click .guide-back: file://" + (reader / "0001.html").string() +
                   "?view=guided#cover") != std::string::npos);
  CHECK(phone.find("after click .view-switch: " + page + "?view=page#" + ids[0]) !=
        std::string::npos);
  // Space through the whole page: every panel in reading order, and every line of lettering
  // shown at least 16 CSS px high.
  const std::string walk = run(page + "?view=guided", "", "WALK=1");
  std::string order;
  for (const std::string& id : ids) order += " " + id;
  CHECK(walk.find("steps through" + order + "\n") != std::string::npos);
  const size_t at = walk.find("walk-lettering-px: ");
  REQUIRE(at != std::string::npos);
  CHECK(std::stod(walk.substr(at + 19)) >= 16);
}

TEST_CASE("a line lettered over two panels is one line in the transcript") {
  const std::filesystem::path root = testing::scratchDir("publish-joined-line");
  PanelSet panels = testing::makeSyntheticPanels(root / "panels", {.panels = 6, .scenes = 1});
  // The first panel's line goes on in the second's first balloon, as the letterer splits it.
  Balloon& first = panels.panels[0].balloons.front();
  REQUIRE(panels.panels[1].balloons.size() > 0);
  Balloon& rest = panels.panels[1].balloons.front();
  first.kind = rest.kind = BalloonKind::kSpeech;
  first.speaker = rest.speaker = "green";
  first.text = "Stay close to the wall and";
  first.continues = true;
  rest.text = "watch the lift behind us.";
  writePanelSet(panels, root / "panels" / "panels.xml");
  const PanelSet again = readPanelSet(root / "panels" / "panels.xml");
  CHECK(again.panels[0].balloons.front().continues);
  CHECK(!again.panels[1].balloons.front().continues);
  const StyleSheet sheet = StyleSheet::load("classic", {kStyles});
  Book book = layout::layoutBook(again, layout::readLayoutStyle(sheet), 1);
  book.panelsFile = "panels/panels.xml";
  writeBook(book, root / "book.xml");
  book = readBook(root / "book.xml");  // the mark goes through book.xml too
  const publish::PublishOptions options = optionsFor(root, "joined", {"html"});
  publish::publishBook(book, again, root / "panels", publish::readPublishStyle(sheet), options);
  const std::string transcript =
      readWholeFile(root / "out" / "joined" / "reader" / "transcript.html");
  CHECK(transcript.find("Stay close to the wall and watch the lift behind us.") !=
        std::string::npos);
  // Said once: the second panel does not say its half again.
  CHECK(transcript.find("watch the lift behind us.") ==
        transcript.rfind("watch the lift behind us."));
}

TEST_CASE("web's strip shows every panel in one column, with its words, and gaps at scenes") {
  const Published& p = published("web");
  const std::string strip = readWholeFile(p.bookDir / "reader" / "strip.html");
  size_t placed = 0, scenes = 0;
  for (const BookPage& page : p.book.pages) {
    for (const BookRow& row : page.rows) placed += row.panels.size();
    scenes += page.scenesStarting.size();
  }
  size_t figures = 0;
  for (size_t at = strip.find("<figure class=\"strip-panel"); at != std::string::npos;
       at = strip.find("<figure class=\"strip-panel", at + 1))
    ++figures;
  CHECK(figures == placed + 1);  // and the cover
  size_t gaps = 0;
  for (size_t at = strip.find("scene-start"); at != std::string::npos;
       at = strip.find("scene-start", at + 1))
    ++gaps;
  CHECK(gaps + 1 >= scenes);
  CHECK(gaps > 0);
  const std::string text = lower(strip);
  for (const auto& panel : p.panels.panels) {
    for (const auto& balloon : panel.balloons) {
      if (balloon.kind == BalloonKind::kSound) continue;
      std::istringstream in(lower(balloon.text));
      for (std::string word; in >> word;) {
        INFO(word);
        CHECK(text.find(word) != std::string::npos);
      }
    }
  }
  // Pages link to it; a style without the strip has none.
  CHECK(readWholeFile(p.bookDir / "reader" / "0002.html").find("href=\"strip.html\"") !=
        std::string::npos);
  CHECK_FALSE(std::filesystem::exists(published("classic").bookDir / "reader" / "strip.html"));
  const std::string script = quoted(testing::sourceDir() / "tests/publish/check_reader.js");
  const Shell run = shell("VIEWPORT=375x812 node " + script + " chromium 'file://" +
                          (p.bookDir / "reader" / "strip.html").string() + "'");
  INFO(run.output);
  CHECK(run.output.find("error:") == std::string::npos);
  CHECK(run.output.find("broken-image") == std::string::npos);
  CHECK(run.output.find("lettering-font: loaded") != std::string::npos);
  // On a desktop the strip's pictures are its finest, a pixel for each of the screen's (the
  // pixel ratio alone chose the coarsest, stretched four times).
  const Shell desktop = shell("VIEWPORT=1280x900 node " + script + " chromium 'file://" +
                              (p.bookDir / "reader" / "strip.html").string() + "'");
  INFO(desktop.output);
  const size_t density = desktop.output.find("strip-density: ");
  REQUIRE(density != std::string::npos);
  CHECK(std::stod(desktop.output.substr(density + 15)) >= 0.9);
}

TEST_CASE("the gallery index and the transcript load in Chromium with alt on every image") {
  const Published& p = published("web");
  const std::string script = quoted(testing::sourceDir() / "tests/publish/check_reader.js");
  for (const auto& page :
       {p.root / "out" / "index.html", p.bookDir / "reader" / "transcript.html"}) {
    const Shell run = shell("node " + script + " chromium 'file://" + page.string() + "'");
    INFO(run.output);
    CHECK(run.output.find("error:") == std::string::npos);
    CHECK(run.output.find("image-without-") == std::string::npos);
    CHECK(run.output.find("broken-image") == std::string::npos);
  }
  const std::string index = readWholeFile(p.root / "out" / "index.html");
  CHECK(index.find("loading=\"lazy\"") != std::string::npos);
}

TEST_CASE("a reader page prefetches the next page and offers three resolutions") {
  const Published& p = published("classic");
  const std::string html = readWholeFile(p.bookDir / "reader" / "0002.html");
  CHECK(html.find("<link rel=\"next prefetch\" href=\"0003.html\">") != std::string::npos);
  CHECK(html.find("srcset=\"tiles/0002-01-1x.jpg 1x, tiles/0002-01.jpg 2x, "
                  "tiles/0002-01-3x.jpg 3x\"") != std::string::npos);
  const auto tiles = p.bookDir / "reader" / "tiles";
  CHECK(std::filesystem::file_size(tiles / "0002-01-3x.jpg") >
        std::filesystem::file_size(tiles / "0002-01.jpg"));
  CHECK(std::filesystem::file_size(tiles / "0002-01.jpg") >
        std::filesystem::file_size(tiles / "0002-01-1x.jpg"));
  CHECK(html.find("loading=\"lazy\"") != std::string::npos);
  CHECK(html.find("class=\"transcript\"") != std::string::npos);
  CHECK(html.find("prefers-color-scheme") == std::string::npos);  // dark mode lives in the CSS
  CHECK(
      readWholeFile(p.root / "out" / "assets" / "gallery.css").find("prefers-color-scheme: dark") !=
      std::string::npos);
}

TEST_CASE("the level switch lands on the page of the other book at the same moment") {
  const std::vector<publish::LevelLink> levels = {{"green-lod1", 1}, {"green-lod2", 2}};
  const auto root = testing::scratchDir("publish-levels");
  std::vector<publish::PublishedBook> books;
  const StyleSheet sheet = StyleSheet::load("web", {kStyles});
  const auto style = publish::readPublishStyle(sheet);
  for (const int lod : {1, 2}) {
    PanelSet panels = testing::makeSyntheticPanels(root / ("panels" + std::to_string(lod)),
                                                   {.panels = lod == 1 ? 12 : 30, .scenes = 3});
    panels.levelOfDetail = lod;
    Book book = layout::layoutBook(panels, layout::readLayoutStyle(sheet), 1);
    publish::PublishOptions options;
    options.formats = {"html"};
    options.outDir = root / "out";
    options.bookId = publish::bookIdFor(book);
    options.templatesDir = kTemplates;
    options.levels = levels;
    books.push_back(publish::publishBook(book, panels, root / ("panels" + std::to_string(lod)),
                                         style, options));
    publish::writeGallery(books, style, kTemplates, root / "out");
    if (lod == 2) {
      // The page where scene 2 starts in the detailed book, asked for by its first moment.
      for (size_t i = 0; i < book.pages.size(); ++i) {
        for (const int scene : book.pages[i].scenesStarting) {
          if (scene != 2) continue;
          int first = -1;
          for (const BookRow& row : book.pages[i].rows) {
            for (const BookPanel& placed : row.panels) {
              for (const Panel& panel : panels.panels) {
                if (panel.id == placed.panel && (first < 0 || panel.tick < first))
                  first = panel.tick;
              }
            }
          }
          REQUIRE(first >= 0);
          char file[32];
          std::snprintf(file, sizeof file, "%04zu.html", i + 1);
          const auto link = "file://" +
                            (root / "out" / "green-lod2" / "reader" / "0001.html").string() +
                            "?tick=" + std::to_string(first);
          const Shell run =
              shell("node " + quoted(testing::sourceDir() / "tests/publish/check_reader.js") +
                    " chromium '" + link + "'");
          INFO(run.output);
          CHECK(run.output.find("at: file://" +
                                (root / "out" / "green-lod2" / "reader" / file).string()) !=
                std::string::npos);
          CHECK(run.output.find("error:") == std::string::npos);
          // In the guided view, the same page, at the panel that shows that moment.
          const Shell guided =
              shell("node " + quoted(testing::sourceDir() / "tests/publish/check_reader.js") +
                    " chromium '" + link + "&view=guided'");
          INFO(guided.output);
          CHECK(guided.output.find("at: file://" +
                                   (root / "out" / "green-lod2" / "reader" / file).string() +
                                   "?view=guided#") != std::string::npos);
        }
      }
    }
  }
  const std::string html = readWholeFile(root / "out" / "green-lod1" / "reader" / "0002.html");
  CHECK(html.find("href=\"../../green-lod2/reader/0001.html?tick=") != std::string::npos);
  CHECK(html.find("aria-current=\"page\">Level 1</a>") != std::string::npos);
}

TEST_CASE("text from the log stays inert in the HTML, the SVG and the PDF metadata") {
  const Published p = publishWith("classic", "publish-hostile", true);
  const std::string hostile = " <script>alert('x')</script> (a \\ b) & \"q\"";
  for (const auto& file : p.result.files) {
    if (std::filesystem::path(file).extension() != ".html") continue;
    const std::string html = readWholeFile(p.root / "out" / file);
    INFO(file);
    CHECK(html.find("<script>alert") == std::string::npos);
  }
  const std::string page = readWholeFile(p.bookDir / "reader" / "0002.html");
  CHECK(page.find("&lt;script&gt;alert(") != std::string::npos);
  const Shell info = shell("pdfinfo " + quoted(pdfOf(p)));
  CHECK(field(info.output, "Title") == "Green in MAP01" + hostile);
  CHECK(shell("qpdf --check " + quoted(pdfOf(p))).status == 0);
  const Shell svg = shell("xmllint --noout " + quoted(p.bookDir / "svg" / "0001.svg"));
  CHECK(svg.status == 0);
  writeFileAtomically(p.root / "ComicInfo.xml",
                      zipEntry(p.bookDir / (p.result.id + ".cbz"), "ComicInfo.xml"));
  CHECK(shell("xmllint --noout --schema " +
              quoted(testing::sourceDir() / "tests/publish/comicinfo.xsd") + " " +
              quoted(p.root / "ComicInfo.xml"))
            .status == 0);
}

// Publishes a six-panel book whose third image is changed by `plant` first.
void publishPlanted(const std::filesystem::path& root,
                    const std::function<void(const std::filesystem::path&)>& plant) {
  const PanelSet panels = testing::makeSyntheticPanels(root / "panels", {.panels = 6});
  plant(root / "panels" / "p0003.png");
  const StyleSheet sheet = StyleSheet::load("a4", {kStyles});
  const Book book = layout::layoutBook(panels, layout::readLayoutStyle(sheet), 1);
  publish::PublishOptions options;
  options.outDir = root / "out";
  options.bookId = "book";
  options.templatesDir = kTemplates;
  publish::publishBook(book, panels, root / "panels", publish::readPublishStyle(sheet), options);
}

TEST_CASE("letters of size 0pt are refused at the size, not blamed on min-size") {
  auto errorOf = [](const std::string& lettering) {
    try {
      publish::readPublishStyle(
          StyleSheet::parse("[lettering]\n" + lettering, "mine.toml", {kStyles}));
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  CHECK_THAT(errorOf("size = \"0pt\"\n"),
             Catch::StartsWith("mine.toml:2: 'lettering.size': letters of 0pt cannot be read"));
  CHECK_THAT(errorOf("size = \"6pt\"\nmin-size = \"7pt\"\n"),
             Catch::Contains("'lettering.min-size': 7pt is larger than size (6pt)"));
}

TEST_CASE("a SOURCE_DATE_EPOCH past the year 9999 is refused, not written as a bad date") {
  ::setenv("SOURCE_DATE_EPOCH", "253402300800", 1);
  CHECK_THROWS_WITH(publish::sourceDateEpoch(), Catch::Contains("after the year 9999"));
  ::setenv("SOURCE_DATE_EPOCH", "253402300799", 1);
  CHECK(publish::sourceDateEpoch() == 253402300799);
  ::unsetenv("SOURCE_DATE_EPOCH");
}

TEST_CASE("a book placing a panel panels.xml lacks is an error naming the book's own file") {
  const auto root = testing::scratchDir("publish-unknown-panel");
  const PanelSet panels = testing::makeSyntheticPanels(root / "panels", {.panels = 6});
  const StyleSheet sheet = StyleSheet::load("a4", {kStyles});
  Book book = layout::layoutBook(panels, layout::readLayoutStyle(sheet), 1);
  book.pages[1].rows.front().panels.front().panel = "p9999";
  publish::PublishOptions options = optionsFor(root, "book", {"pdf"});
  options.bookFile = (root / "stages" / "mine" / "book.xml").string();
  CHECK_THROWS_WITH(publish::publishBook(book, panels, root / "panels",
                                         publish::readPublishStyle(sheet), options),
                    Catch::StartsWith(options.bookFile + ": the book places panel 'p9999'"));
}

TEST_CASE("a missing panel image is an input error naming the file") {
  const auto root = testing::scratchDir("publish-missing");
  auto plant = [](const std::filesystem::path& image) { std::filesystem::remove(image); };
  CHECK_THROWS_WITH(publishPlanted(root, plant), Catch::Contains("p0003.png"));
}

TEST_CASE("a panel image whose header claims 16384x16384 is refused before it is decoded") {
  const auto root = testing::scratchDir("publish-huge");
  auto plant = [](const std::filesystem::path& image) {
    // The signature and an IHDR of 16384 x 16384 RGBA, and no pixels.
    const std::string header("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\0\0\x40\0\0\0\x40\0\x08\x06\0\0\0",
                             29);
    std::ofstream(image, std::ios::binary) << header << std::string(4, '\0');
  };
  CHECK_THROWS_WITH(publishPlanted(root, plant),
                    Catch::Contains("'p0003.png' is 16384x16384, panels.xml says 800x600"));
}

TEST_CASE("a panel image linked from outside the panels folder is refused") {
  const auto root = testing::scratchDir("publish-linked");
  auto plant = [&](const std::filesystem::path& image) {
    std::filesystem::copy_file(image, root / "outside.png");
    std::filesystem::remove(image);
    std::filesystem::create_symlink(root / "outside.png", image);
  };
  CHECK_THROWS_WITH(publishPlanted(root, plant),
                    Catch::Contains("p0003.png: is a symbolic link, and none is followed inside"));
}

TEST_CASE("a font family that is not installed is a warning naming it") {
  const auto root = testing::scratchDir("publish-font");
  const PanelSet panels = testing::makeSyntheticPanels(root / "panels", {.panels = 4});
  const StyleSheet sheet = StyleSheet::parse(
      "extends = \"a4\"\n[lettering]\nfont = \"No Such Lettering\"\n", "mine.toml", {kStyles});
  const Book book = layout::layoutBook(panels, layout::readLayoutStyle(sheet), 1);
  publish::PublishOptions options;
  options.formats = {"png"};
  options.outDir = root / "out";
  options.bookId = "book";
  options.templatesDir = kTemplates;
  const auto done = publish::publishBook(book, panels, root / "panels",
                                         publish::readPublishStyle(sheet), options);
  REQUIRE(done.warnings.size() == 1);
  CHECK(done.warnings[0].find("'No Such Lettering'") != std::string::npos);
}

TEST_CASE("characters no installed font has are a warning naming them; emoji have a font") {
  const auto root = testing::scratchDir("publish-glyphs");
  const PanelSet panels = testing::makeSyntheticPanels(root / "panels", {.panels = 4});
  const StyleSheet sheet = StyleSheet::load("a4", {kStyles});
  Book book = layout::layoutBook(panels, layout::readLayoutStyle(sheet), 1);
  int balloons = 0;
  for (BookPage& page : book.pages)
    for (BookRow& row : page.rows)
      for (BookPanel& panel : row.panels)
        for (Balloon& balloon : panel.balloons)
          balloon.text = ++balloons == 1 ? "Nice \U0001F600" : "Odd \U0010FFFD";
  REQUIRE(balloons >= 2);
  publish::PublishOptions options;
  options.formats = {"pdf"};
  options.outDir = root / "out";
  options.bookId = "book";
  options.templatesDir = kTemplates;
  const auto done = publish::publishBook(book, panels, root / "panels",
                                         publish::readPublishStyle(sheet), options);
  REQUIRE(done.warnings.size() == 1);
  CHECK_THAT(done.warnings[0], Catch::Contains("U+10FFFD") && Catch::Contains("boxes"));
  CHECK_THAT(done.warnings[0], !Catch::Contains("U+1F600"));  // fonts-noto-color-emoji has it
}

TEST_CASE("gamecomic layout and publish make a book from panels.xml") {
  const auto root = testing::scratchDir("cli-publish");
  testing::makeSyntheticPanels(root / "panels", {.panels = 10});
  const auto layoutRun =
      testing::runProgram("layout " + quoted(root / "panels") + " --style-sheet a4 --seed 5 -o " +
                          quoted(root / "book" / "book.xml"));
  INFO(layoutRun.output);
  REQUIRE(layoutRun.status == 0);
  const auto publishRun = testing::runProgram("publish " + quoted(root / "book" / "book.xml") +
                                              " --formats pdf,html,cbz -o " + quoted(root / "out"));
  INFO(publishRun.output);
  REQUIRE(publishRun.status == 0);
  CHECK(std::filesystem::exists(root / "out" / "green-lod2" / "green-lod2.pdf"));
  CHECK(std::filesystem::exists(root / "out" / "green-lod2" / "green-lod2.cbz"));
  CHECK(std::filesystem::exists(root / "out" / "index.html"));
  CHECK(!std::filesystem::exists(root / "out" / "green-lod2" / "svg"));

  // Published again over an older book of more pages: none of its pages is left.
  std::ofstream(root / "out" / "green-lod2" / "reader" / "0099.html") << "an older page";
  REQUIRE(testing::runProgram("publish " + quoted(root / "book" / "book.xml") +
                              " --formats pdf,html,cbz -o " + quoted(root / "out"))
              .status == 0);
  CHECK(std::filesystem::exists(root / "out" / "green-lod2" / "green-lod2.pdf"));
  CHECK_FALSE(std::filesystem::exists(root / "out" / "green-lod2" / "reader" / "0099.html"));
  CHECK_FALSE(std::filesystem::exists(root / "out" / ".incoming"));

  // A folder of the book's name that publish did not make is kept, and nothing is published.
  std::filesystem::create_directories(root / "mine" / "green-lod2");
  std::ofstream(root / "mine" / "green-lod2" / "notes.txt") << "my notes";
  const auto refused = testing::runProgram("publish " + quoted(root / "book" / "book.xml") +
                                           " --formats pdf -o " + quoted(root / "mine"));
  CHECK(refused.status == 1);
  CHECK_THAT(refused.output, Catch::Contains("green-lod2: holds no book that publish made"));
  CHECK(readWholeFile(root / "mine" / "green-lod2" / "notes.txt") == "my notes");
}

TEST_CASE("gamecomic layout with a misspelt style key exits 1 naming the file and line") {
  const auto root = testing::scratchDir("cli-bad-style");
  testing::makeSyntheticPanels(root / "panels", {.panels = 3});
  writeFileAtomically(root / "mine.toml", "extends = \"classic\"\n[layout]\nrows-per-pag = 3\n");
  const auto run =
      testing::runProgram("layout " + quoted(root / "panels") + " --style-sheet " +
                          quoted(root / "mine.toml") + " -o " + quoted(root / "book.xml"));
  CHECK(run.status == 1);
  CHECK(run.output.find(
            "mine.toml:3: unknown key 'layout.rows-per-pag' (did you mean 'rows-per-page'?)") !=
        std::string::npos);
  CHECK(!std::filesystem::exists(root / "book.xml"));
}

TEST_CASE("gamecomic publish with an unknown format exits 2") {
  const auto root = testing::scratchDir("cli-bad-format");
  const auto run = testing::runProgram("publish " + quoted(root / "book.xml") +
                                       " --formats pdf,epub -o " + quoted(root / "out"));
  CHECK(run.status == 2);
  CHECK(run.output.find("unknown format 'epub'") != std::string::npos);
}

}  // namespace gamecomic
