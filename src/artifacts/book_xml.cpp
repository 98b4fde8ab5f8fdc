// book.xml: reading (strict) and writing (canonical) the book artifact.
#include <tinyxml2.h>

#include <cmath>
#include <sstream>

#include "artifacts/book.h"
#include "core/atomic_file.h"
#include "core/text.h"
#include "core/xml_fields.h"

namespace gamecomic {
namespace {

const std::vector<std::string> kTypeLetters = {"B", "S", "F", "N"};
const std::vector<std::string> kBalloonKinds = {"speech",  "shout",   "whisper",
                                                "thought", "caption", "sound"};
const std::vector<std::string> kFits = {"regular", "expanded", "fallback", "short", "peak"};
const std::vector<std::string> kPageKinds = {"title", "story", "end", "blank", "cast"};
constexpr double kLimit = 1e6;

void pushNumber(tinyxml2::XMLPrinter& out, const char* name, double value) {
  // Three decimals of a point are far below what print or screen can show, and keep the file
  // readable and stable.
  out.PushAttribute(name, formatNumber(std::round(value * 1000) / 1000 + 0.0).c_str());
}

void pushRect(tinyxml2::XMLPrinter& out, const Rect& rect, const std::string& prefix) {
  pushNumber(out, (prefix + "x").c_str(), rect.x);
  pushNumber(out, (prefix + "y").c_str(), rect.y);
  pushNumber(out, (prefix + "width").c_str(), rect.width);
  pushNumber(out, (prefix + "height").c_str(), rect.height);
}

Rect readRect(XmlFields& fields, const std::string& prefix) {
  Rect rect;
  rect.x = fields.requiredNumber((prefix + "x").c_str(), -kLimit, kLimit);
  rect.y = fields.requiredNumber((prefix + "y").c_str(), -kLimit, kLimit);
  rect.width = fields.requiredNumber((prefix + "width").c_str(), 0, kLimit);
  rect.height = fields.requiredNumber((prefix + "height").c_str(), 0, kLimit);
  return rect;
}

void writePanel(tinyxml2::XMLPrinter& out, const BookPanel& panel, const char* element) {
  out.OpenElement(element);
  out.PushAttribute("ref", panel.panel.c_str());
  out.PushAttribute("type", kTypeLetters[static_cast<size_t>(panel.type)].c_str());
  pushNumber(out, "ratio", panel.ratio);
  pushRect(out, panel.rect, "");
  pushRect(out, panel.crop, "crop-");
  out.PushAttribute("scene", panel.scene);
  out.PushAttribute("description", panel.description.c_str());
  for (const auto& balloon : panel.balloons) {
    out.OpenElement("balloon");
    out.PushAttribute("kind", kBalloonKinds[static_cast<size_t>(balloon.kind)].c_str());
    if (!balloon.speaker.empty()) out.PushAttribute("speaker", balloon.speaker.c_str());
    if (!balloon.speakerName.empty())
      out.PushAttribute("speaker-name", balloon.speakerName.c_str());
    pushRect(out, balloon.box, "");
    if (balloon.tail) {
      pushNumber(out, "tail-x", balloon.tail->x);
      pushNumber(out, "tail-y", balloon.tail->y);
    }
    if (balloon.fontSize > 0) pushNumber(out, "font-size", balloon.fontSize);
    if (balloon.continues) out.PushAttribute("continues", 1);
    out.PushText(balloon.text.c_str());
    out.CloseElement(true);
  }
  out.CloseElement();
}

BookPanel readPanel(const tinyxml2::XMLElement& element, const std::string& file) {
  XmlFields fields(element, file);
  BookPanel panel;
  panel.panel = fields.required("ref");
  panel.type = static_cast<PanelType>(fields.choice("type", kTypeLetters, 3));
  panel.ratio = fields.number("ratio", 1, 0.01, 100);
  panel.rect = readRect(fields, "");
  panel.crop = readRect(fields, "crop-");
  if (panel.rect.empty() || panel.crop.empty())
    fields.fail("a panel needs a non-empty rectangle and crop");
  panel.scene = static_cast<int>(fields.integer("scene", 0, 0, 1'000'000));
  panel.description = fields.text("description");
  fields.finish();
  rejectUnknownChildren(element, file, {"balloon"});
  for (const auto* child = element.FirstChildElement(); child;
       child = child->NextSiblingElement()) {
    XmlFields b(*child, file);
    Balloon balloon;
    balloon.kind = static_cast<BalloonKind>(b.choice("kind", kBalloonKinds, 0));
    balloon.speaker = b.text("speaker");
    balloon.speakerName = b.text("speaker-name");
    balloon.box = readRect(b, "");
    const auto tailX = b.optionalNumber("tail-x", -kLimit, kLimit);
    const auto tailY = b.optionalNumber("tail-y", -kLimit, kLimit);
    if (tailX.has_value() != tailY.has_value()) b.fail("<balloon> needs both tail-x and tail-y");
    if (tailX) balloon.tail = Point{*tailX, *tailY};
    balloon.fontSize = b.number("font-size", 0, 0, 1000);
    balloon.continues = b.flag("continues", false);
    b.finish();
    rejectUnknownChildren(*child, file, {});
    balloon.text = child->GetText() ? child->GetText() : "";
    if (balloon.text.empty()) b.fail("<balloon> has no text");
    panel.balloons.push_back(std::move(balloon));
  }
  return panel;
}

std::string joinNumbers(const std::vector<int>& numbers) {
  std::string out;
  for (const int n : numbers) out += (out.empty() ? "" : " ") + std::to_string(n);
  return out;
}

}  // namespace

const char* rowFitName(RowFit fit) { return kFits[static_cast<size_t>(fit)].c_str(); }

void writeBook(const Book& book, const std::filesystem::path& path) {
  tinyxml2::XMLPrinter out;
  out.PushHeader(false, true);
  out.OpenElement("book");
  out.PushAttribute("format", "gamecomic-book");
  out.PushAttribute("version", kBookFormatVersion);
  out.PushAttribute("panels", book.panelsFile.c_str());
  out.PushAttribute("style-sheet", book.styleSheet.c_str());
  out.PushAttribute("seed", std::to_string(book.seed).c_str());
  out.PushAttribute("title", book.title.c_str());
  out.PushAttribute("session", book.session.c_str());
  out.PushAttribute("map", book.map.c_str());
  if (!book.levelName.empty()) out.PushAttribute("level-name", book.levelName.c_str());
  out.PushAttribute("pov", book.pov.c_str());
  out.PushAttribute("pov-name", book.povName.c_str());
  out.PushAttribute("lod", book.levelOfDetail);
  if (!book.date.empty()) out.PushAttribute("date", book.date.c_str());

  const PageGeometry& g = book.geometry;
  out.OpenElement("geometry");
  pushNumber(out, "width", g.width);
  pushNumber(out, "height", g.height);
  pushNumber(out, "bleed", g.bleed);
  pushNumber(out, "slug", g.slug);
  pushRect(out, g.live, "live-");
  out.PushAttribute("marks", g.cropMarks ? "crop" : "none");
  out.PushAttribute("direction", g.rightToLeft ? "rtl" : "ltr");
  out.PushAttribute("color", g.grayscale ? "gray" : "color");
  if (g.outsideBleed) out.PushAttribute("bleed-edges", "outside");
  if (g.safeMargin > 0) pushNumber(out, "safe-margin", g.safeMargin);
  if (g.separateCover) {
    out.PushAttribute("cover", "separate");
    pushNumber(out, "paper-thickness", g.paperThickness);
  }
  out.PushAttribute("panels-per-row", book.panelsPerRow);
  pushNumber(out, "regular-width", book.regularWidth);
  pushNumber(out, "gutter", book.gutter);
  pushNumber(out, "row-height", book.rowHeight);
  out.CloseElement();

  for (const auto& scene : book.scenes) {
    out.OpenElement("scene");
    out.PushAttribute("title", scene.title.c_str());
    out.PushAttribute("zone", scene.zone.c_str());
    if (!scene.zoneName.empty()) out.PushAttribute("zone-name", scene.zoneName.c_str());
    out.PushAttribute("start", scene.startTick);
    out.PushAttribute("end", scene.endTick);
    out.CloseElement();
  }
  for (const auto& page : book.pages) {
    out.OpenElement("page");
    out.PushAttribute("kind", kPageKinds[static_cast<size_t>(page.kind)].c_str());
    out.PushAttribute("number", page.number);
    out.PushAttribute("label", page.label.c_str());
    if (!page.scenesStarting.empty()) {
      out.PushAttribute("scenes", joinNumbers(page.scenesStarting).c_str());
    }
    for (const auto& art : page.art) writePanel(out, art, "art");
    for (const auto& row : page.rows) {
      out.OpenElement("row");
      pushNumber(out, "y", row.y);
      pushNumber(out, "height", row.height);
      out.PushAttribute("fit", rowFitName(row.fit));
      for (const auto& panel : row.panels) writePanel(out, panel, "panel");
      out.CloseElement();
    }
    out.CloseElement();
  }
  out.CloseElement();
  writeFileAtomically(path, std::string_view(out.CStr(), static_cast<size_t>(out.CStrSize() - 1)));
}

Book readBook(const std::filesystem::path& path) {
  const std::string file = path.string();
  const std::string text = readWholeFile(path);
  tinyxml2::XMLDocument document;
  const tinyxml2::XMLElement* root = &parseXmlDocument(document, text, file);
  if (std::string(root->Name()) != "book") {
    throw InputError(FileLoc{file, root->GetLineNum()}, "expected a <book> document");
  }
  XmlFields fields(*root, file);
  if (fields.required("format") != "gamecomic-book") fields.fail("format must be 'gamecomic-book'");
  const long long version = fields.requiredInteger("version", 0, 1'000'000);
  if (version != kBookFormatVersion) {
    fields.fail("book format version " + std::to_string(version) + " is not supported (this " +
                "program reads version " + std::to_string(kBookFormatVersion) + ")");
  }
  Book book;
  book.panelsFile = fields.required("panels");
  book.styleSheet = fields.text("style-sheet");
  const std::string seed = fields.text("seed", "1");
  const auto parsedSeed = parseInteger(seed);
  if (!parsedSeed || *parsedSeed < 0) fields.fail("seed '" + seed + "' is not a whole number");
  book.seed = static_cast<uint64_t>(*parsedSeed);
  book.title = fields.text("title");
  book.session = fields.text("session");
  book.map = fields.text("map");
  book.levelName = fields.text("level-name");
  book.pov = fields.text("pov");
  book.povName = fields.text("pov-name");
  book.levelOfDetail = static_cast<int>(fields.integer("lod", 0, 0, 4));
  book.date = fields.text("date");
  if (!book.date.empty() && !isIsoDate(book.date)) {
    fields.fail("date '" + book.date + "' is not YYYY-MM-DD or YYYY-MM-DDThh:mm:ss");
  }
  fields.finish();
  rejectUnknownChildren(*root, file, {"geometry", "scene", "page"});

  const auto* geometry = root->FirstChildElement("geometry");
  if (!geometry) fields.fail("<book> has no <geometry>");
  {
    XmlFields g(*geometry, file);
    PageGeometry& out = book.geometry;
    out.width = g.requiredNumber("width", 72, 14400);
    out.height = g.requiredNumber("height", 72, 14400);
    out.bleed = g.number("bleed", 0, 0, 720);
    out.slug = g.number("slug", 0, 0, 720);
    out.live = readRect(g, "live-");
    out.cropMarks = g.choice("marks", {"none", "crop"}, 0) == 1;
    out.rightToLeft = g.choice("direction", {"ltr", "rtl"}, 0) == 1;
    out.grayscale = g.choice("color", {"color", "gray"}, 0) == 1;
    out.outsideBleed = g.choice("bleed-edges", {"all", "outside"}, 0) == 1;
    out.separateCover = g.choice("cover", {"inside", "separate"}, 0) == 1;
    out.paperThickness = g.number("paper-thickness", out.paperThickness, 0, 72);
    out.safeMargin = g.number("safe-margin", 0, 0, 720);
    book.panelsPerRow = static_cast<int>(g.integer("panels-per-row", 4, 1, 8));
    book.regularWidth = g.number("regular-width", 0, 0, kLimit);
    book.gutter = g.number("gutter", 0, 0, kLimit);
    book.rowHeight = g.number("row-height", 0, 0, kLimit);
    g.finish();
  }
  for (const auto* child = root->FirstChildElement(); child; child = child->NextSiblingElement()) {
    const std::string name = child->Name();
    if (name == "scene") {
      XmlFields s(*child, file);
      PanelScene scene;
      scene.title = s.text("title");
      scene.zone = s.text("zone");
      scene.zoneName = s.text("zone-name");
      scene.startTick = static_cast<int>(s.integer("start", 0, 0, 2'000'000'000));
      scene.endTick =
          static_cast<int>(s.integer("end", scene.startTick, scene.startTick, 2'000'000'000));
      s.finish();
      book.scenes.push_back(std::move(scene));
    } else if (name == "page") {
      XmlFields p(*child, file);
      BookPage page;
      page.kind = static_cast<PageKind>(p.choice("kind", kPageKinds, 1));
      page.number = static_cast<int>(p.integer("number", 0, 0, 1'000'000));
      page.label = p.text("label", std::to_string(page.number));
      std::istringstream scenes(p.text("scenes"));
      for (std::string word; scenes >> word;) {
        const auto index = parseInteger(word);
        if (!index || *index < 0 || *index > 1'000'000)
          p.fail("scenes: '" + word + "' is not a scene index");
        page.scenesStarting.push_back(static_cast<int>(*index));
      }
      p.finish();
      rejectUnknownChildren(*child, file, {"art", "row"});
      for (const auto* part = child->FirstChildElement(); part; part = part->NextSiblingElement()) {
        if (std::string(part->Name()) == "art") {
          page.art.push_back(readPanel(*part, file));
          continue;
        }
        XmlFields r(*part, file);
        BookRow row;
        row.y = r.requiredNumber("y", -kLimit, kLimit);
        row.height = r.requiredNumber("height", 0, kLimit);
        row.fit = static_cast<RowFit>(r.choice("fit", kFits, 0));
        r.finish();
        rejectUnknownChildren(*part, file, {"panel"});
        for (const auto* panel = part->FirstChildElement(); panel;
             panel = panel->NextSiblingElement()) {
          row.panels.push_back(readPanel(*panel, file));
        }
        page.rows.push_back(std::move(row));
      }
      book.pages.push_back(std::move(page));
    }
  }
  for (const auto& page : book.pages) {
    for (const int scene : page.scenesStarting) {
      if (!book.scenes.empty() && scene >= static_cast<int>(book.scenes.size())) {
        throw InputError(FileLoc{file, 0}, "page " + page.label + " starts scene " +
                                               std::to_string(scene) +
                                               ", which the book does not have");
      }
    }
  }
  return book;
}

}  // namespace gamecomic
