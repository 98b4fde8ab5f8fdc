// panels.xml: reading (strict) and writing (canonical) the panels artifact.
#include "artifacts/panel_set.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <set>

#include "core/atomic_file.h"
#include "core/text.h"
#include "core/xml_fields.h"

namespace gamecomic {
namespace {

const std::vector<std::string> kTypeLetters = {"B", "S", "F", "N"};
const std::vector<std::string> kBalloonKinds = {"speech",  "shout",   "whisper",
                                                "thought", "caption", "sound"};
constexpr int kMaxImageSide = 16384;

bool isSafeId(const std::string& id) {
  if (id.empty() || id.size() > 128) return false;
  for (const char c : id) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_' || c == '.';
    if (!ok) return false;
  }
  return id.front() != '.';
}

// An image named in panels.xml must stay inside the panels folder.
bool isSafeRelativePath(const std::string& path) {
  if (path.empty() || path.front() == '/' || path.find('\\') != std::string::npos) return false;
  for (const auto& part : std::filesystem::path(path)) {
    if (part == ".." || part == ".") return false;
  }
  return true;
}

Rect readRect(XmlFields& fields, double limit) {
  Rect rect;
  rect.x = fields.requiredNumber("x", -limit, limit);
  rect.y = fields.requiredNumber("y", -limit, limit);
  rect.width = fields.requiredNumber("width", 0, limit);
  rect.height = fields.requiredNumber("height", 0, limit);
  return rect;
}

Balloon readBalloon(const tinyxml2::XMLElement& element, const std::string& file) {
  XmlFields fields(element, file);
  Balloon balloon;
  balloon.kind = static_cast<BalloonKind>(fields.choice("kind", kBalloonKinds, 0));
  balloon.speaker = fields.text("speaker");
  balloon.speakerName = fields.text("speaker-name");
  balloon.box = readRect(fields, 1e6);
  const auto tailX = fields.optionalNumber("tail-x", -1e6, 1e6);
  const auto tailY = fields.optionalNumber("tail-y", -1e6, 1e6);
  if (tailX.has_value() != tailY.has_value()) fields.fail("<balloon> needs both tail-x and tail-y");
  if (tailX) balloon.tail = Point{*tailX, *tailY};
  balloon.fontSize = fields.number("font-size", 0, 0, 1000);
  balloon.continues = fields.flag("continues", false);
  fields.finish();
  rejectUnknownChildren(element, file, {});
  balloon.text = element.GetText() ? element.GetText() : "";
  if (balloon.text.empty()) fields.fail("<balloon> has no text");
  return balloon;
}

// A larger render of the panel's picture: it covers the whole image.
PanelPrint readPrint(const tinyxml2::XMLElement& element, const std::string& file,
                     const Panel& panel) {
  XmlFields fields(element, file);
  PanelPrint print;
  print.image = fields.required("image");
  if (!isSafeRelativePath(print.image)) {
    fields.fail("image '" + print.image + "' must be a path inside the panels folder");
  }
  print.width = static_cast<int>(fields.requiredInteger("width", 1, kMaxImageSide));
  print.height = static_cast<int>(fields.requiredInteger("height", 1, kMaxImageSide));
  print.scale = fields.requiredNumber("scale", 0.01, 64);
  print.x = fields.number("x", 0, -4.0 * kMaxImageSide, 0);
  print.y = fields.number("y", 0, -4.0 * kMaxImageSide, 0);
  const Rect area = print.area();
  if (area.right() < panel.width - 1 || area.bottom() < panel.height - 1) {
    fields.fail("a print of a " + std::to_string(panel.width) + "x" + std::to_string(panel.height) +
                " panel covers the whole image, this one ends at " + formatNumber(area.right()) +
                "," + formatNumber(area.bottom()));
  }
  fields.finish();
  rejectUnknownChildren(element, file, {});
  return print;
}

Panel readPanel(const tinyxml2::XMLElement& element, const std::string& file, int sceneCount) {
  XmlFields fields(element, file);
  Panel panel;
  panel.loc = fields.loc();
  panel.id = fields.required("id");
  if (!isSafeId(panel.id)) {
    fields.fail("panel id '" + panel.id + "' must be letters, digits, '-', '_' or '.'");
  }
  panel.image = fields.required("image");
  if (!isSafeRelativePath(panel.image)) {
    fields.fail("image '" + panel.image + "' must be a path inside the panels folder");
  }
  panel.mask = fields.text("mask");
  if (!panel.mask.empty() && !isSafeRelativePath(panel.mask)) {
    fields.fail("mask '" + panel.mask + "' must be a path inside the panels folder");
  }
  panel.width = static_cast<int>(fields.requiredInteger("width", 1, kMaxImageSide));
  panel.height = static_cast<int>(fields.requiredInteger("height", 1, kMaxImageSide));
  panel.type = static_cast<PanelType>(fields.choice("type", kTypeLetters, 3));
  panel.peak = fields.flag("peak", false);
  panel.scene =
      static_cast<int>(fields.integer("scene", 0, 0, sceneCount > 0 ? sceneCount - 1 : 1'000'000));
  panel.tick = static_cast<int>(fields.integer("tick", 0, 0, 2'000'000'000));
  panel.mainEntity = fields.text("main");
  panel.description = fields.text("description");
  fields.finish();
  rejectUnknownChildren(element, file, {"foreground", "entity", "balloon", "print"});
  const double limit = 4.0 * kMaxImageSide;
  for (const auto* child = element.FirstChildElement(); child;
       child = child->NextSiblingElement()) {
    const std::string name = child->Name();
    if (name == "foreground") {
      XmlFields box(*child, file);
      panel.foreground = readRect(box, limit);
      box.finish();
    } else if (name == "entity") {
      XmlFields entity(*child, file);
      PanelEntity seen;
      seen.id = entity.required("id");
      seen.head.x = entity.number("head-x", 0, -limit, limit);
      seen.head.y = entity.number("head-y", 0, -limit, limit);
      seen.box = readRect(entity, limit);
      entity.finish();
      panel.entities.push_back(std::move(seen));
    } else if (name == "print") {
      panel.prints.push_back(readPrint(*child, file, panel));
    } else {
      panel.balloons.push_back(readBalloon(*child, file));
    }
  }
  return panel;
}

void writeRect(tinyxml2::XMLPrinter& out, const Rect& rect) {
  out.PushAttribute("x", formatNumber(rect.x).c_str());
  out.PushAttribute("y", formatNumber(rect.y).c_str());
  out.PushAttribute("width", formatNumber(rect.width).c_str());
  out.PushAttribute("height", formatNumber(rect.height).c_str());
}

}  // namespace

namespace {

std::string lowered(std::string_view text) {
  std::string low;
  for (const char c : text) low += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return low;
}

// Whether a level's name names a place ("Hydroelectric Plant", "Land of the Lost"): its head
// word (the last, or the one before "of") is a word for a place. "Be Quiet" and "No Regrets"
// are titles, not places.
bool namesAPlace(std::string_view levelName) {
  static const char* const kPlaces[] = {
      "area",      "armory",    "armoury",   "base",     "bastion",    "bay",       "burrow",
      "cave",      "caverns",   "caves",     "cell",     "center",     "centre",    "citadel",
      "city",      "complex",   "computing", "control",  "datacenter", "depot",     "depths",
      "disposal",  "facility",  "factory",   "fortress", "gate",       "hall",      "hangar",
      "intrusion", "jungle",    "keep",      "lab",      "labs",       "lair",      "land",
      "mines",     "outlands",  "outpost",   "plain",    "plant",      "prison",    "processing",
      "quarry",    "railroads", "realm",     "redoubt",  "refinery",   "ruins",     "sewers",
      "site",      "station",   "storage",   "temple",   "tower",      "treatment", "tunnels",
      "vessel",    "warehouse", "works",     "yard",     "zone",       "capitol",   "chambers",
      "pool",      "room",      "pit",       "sector",   "court",      "halls",     "bunker"};
  std::string name = lowered(levelName);
  const size_t of = name.find(" of ");
  if (of != std::string::npos) name.resize(of);
  const size_t space = name.rfind(' ');
  const std::string head = space == std::string::npos ? name : name.substr(space + 1);
  return std::any_of(std::begin(kPlaces), std::end(kPlaces),
                     [&](const char* place) { return head == place; });
}

}  // namespace

std::string placeWords(std::string_view levelName, std::string_view map) {
  if (levelName.empty()) return std::string(map);
  // A name that has its article, or is a name with a number ("Area 51"), takes none.
  const std::string start = lowered(levelName.substr(0, 4));
  const bool takesNone = start.starts_with("the ") || start.starts_with("a ") ||
                         start.starts_with("an ") ||
                         (levelName.back() >= '0' && levelName.back() <= '9');
  if (takesNone) return bidiIsolated(levelName);
  // A title that names no place is quoted, as a level's name: in “Be Quiet”.
  return namesAPlace(levelName) ? "the " + bidiIsolated(levelName)
                                : "\u201c" + bidiIsolated(levelName) + "\u201d";
}

const char* panelTypeLetter(PanelType type) {
  return kTypeLetters[static_cast<size_t>(type)].c_str();
}

const char* balloonKindName(BalloonKind kind) {
  return kBalloonKinds[static_cast<size_t>(kind)].c_str();
}

PanelSet readPanelSet(const std::filesystem::path& path) {
  const std::string file = path.string();
  const std::string text = readWholeFile(path);
  tinyxml2::XMLDocument document;
  const tinyxml2::XMLElement* root = &parseXmlDocument(document, text, file);
  if (std::string(root->Name()) != "panels") {
    throw InputError(FileLoc{file, root->GetLineNum()}, "expected a <panels> document");
  }
  XmlFields fields(*root, file);
  if (fields.required("format") != "gamecomic-panels") {
    fields.fail("format must be 'gamecomic-panels'");
  }
  const long long version = fields.requiredInteger("version", 0, 1'000'000);
  if (version != kPanelsFormatVersion) {
    fields.fail("panels format version " + std::to_string(version) + " is not supported (this " +
                "program reads version " + std::to_string(kPanelsFormatVersion) + ")");
  }
  PanelSet set;
  set.title = fields.text("title");
  set.session = fields.text("session");
  set.map = fields.text("map");
  set.levelName = fields.text("level-name");
  set.pov = fields.text("pov");
  set.povName = fields.text("pov-name");
  set.levelOfDetail = static_cast<int>(fields.integer("lod", 0, 0, 4));
  set.style = fields.text("style");
  set.date = fields.text("date");
  if (!set.date.empty() && !isIsoDate(set.date)) {
    fields.fail("date '" + set.date + "' is not YYYY-MM-DD or YYYY-MM-DDThh:mm:ss");
  }
  fields.finish();
  rejectUnknownChildren(*root, file, {"scene", "character", "panel", "cover"});

  int sceneCount = 0;
  for (const auto* child = root->FirstChildElement("scene"); child;
       child = child->NextSiblingElement("scene")) {
    ++sceneCount;
  }
  std::set<std::string> ids;
  bool panelSeen = false;
  for (const auto* child = root->FirstChildElement(); child; child = child->NextSiblingElement()) {
    if (std::string(child->Name()) == "scene") {
      XmlFields scene(*child, file);
      if (panelSeen) scene.fail("<scene> elements come before the first <panel>");
      PanelScene entry;
      entry.title = scene.text("title");
      entry.zone = scene.text("zone");
      entry.zoneName = scene.text("zone-name");
      entry.startTick = static_cast<int>(scene.integer("start", 0, 0, 2'000'000'000));
      entry.endTick =
          static_cast<int>(scene.integer("end", entry.startTick, entry.startTick, 2'000'000'000));
      scene.finish();
      rejectUnknownChildren(*child, file, {});
      set.scenes.push_back(std::move(entry));
      continue;
    }
    if (std::string(child->Name()) == "character") {
      XmlFields character(*child, file);
      if (panelSeen) character.fail("<character> elements come before the first <panel>");
      CastMember member;
      member.id = character.required("id");
      member.role = character.choice("role", {"player", "monster"}, 0) == 0 ? "player" : "monster";
      member.name = character.required("name");
      member.until = static_cast<int>(character.integer("until", -1, 0, 2'000'000'000));
      character.finish();
      rejectUnknownChildren(*child, file, {});
      set.cast.push_back(std::move(member));
      continue;
    }
    panelSeen = true;
    Panel panel = readPanel(*child, file, sceneCount);
    if (!ids.insert(panel.id).second) {
      throw InputError(panel.loc, "panel id '" + panel.id + "' is used twice");
    }
    if (std::string(child->Name()) == "cover") {
      if (set.cover) throw InputError(panel.loc, "a panel set has one <cover>");
      set.cover = std::move(panel);
    } else {
      set.panels.push_back(std::move(panel));
    }
  }
  return set;
}

namespace {

// One <panel> (or the <cover>) with its children.
void writePanel(tinyxml2::XMLPrinter& out, const Panel& panel, const char* element) {
  out.OpenElement(element);
  out.PushAttribute("id", panel.id.c_str());
  out.PushAttribute("image", panel.image.c_str());
  if (!panel.mask.empty()) out.PushAttribute("mask", panel.mask.c_str());
  out.PushAttribute("width", panel.width);
  out.PushAttribute("height", panel.height);
  out.PushAttribute("type", panelTypeLetter(panel.type));
  if (panel.peak) out.PushAttribute("peak", 1);
  out.PushAttribute("scene", panel.scene);
  out.PushAttribute("tick", panel.tick);
  if (!panel.mainEntity.empty()) out.PushAttribute("main", panel.mainEntity.c_str());
  out.PushAttribute("description", panel.description.c_str());
  if (!panel.foreground.empty()) {
    out.OpenElement("foreground");
    writeRect(out, panel.foreground);
    out.CloseElement();
  }
  for (const auto& entity : panel.entities) {
    out.OpenElement("entity");
    out.PushAttribute("id", entity.id.c_str());
    out.PushAttribute("head-x", formatNumber(entity.head.x).c_str());
    out.PushAttribute("head-y", formatNumber(entity.head.y).c_str());
    writeRect(out, entity.box);
    out.CloseElement();
  }
  for (const auto& balloon : panel.balloons) {
    out.OpenElement("balloon");
    out.PushAttribute("kind", balloonKindName(balloon.kind));
    if (!balloon.speaker.empty()) out.PushAttribute("speaker", balloon.speaker.c_str());
    if (!balloon.speakerName.empty())
      out.PushAttribute("speaker-name", balloon.speakerName.c_str());
    writeRect(out, balloon.box);
    if (balloon.tail) {
      out.PushAttribute("tail-x", formatNumber(balloon.tail->x).c_str());
      out.PushAttribute("tail-y", formatNumber(balloon.tail->y).c_str());
    }
    if (balloon.fontSize > 0)
      out.PushAttribute("font-size", formatNumber(balloon.fontSize).c_str());
    if (balloon.continues) out.PushAttribute("continues", 1);
    out.PushText(balloon.text.c_str());
    out.CloseElement(true);
  }
  for (const auto& print : panel.prints) {
    out.OpenElement("print");
    out.PushAttribute("image", print.image.c_str());
    out.PushAttribute("width", print.width);
    out.PushAttribute("height", print.height);
    out.PushAttribute("scale", formatNumber(print.scale).c_str());
    if (print.x != 0) out.PushAttribute("x", formatNumber(print.x).c_str());
    if (print.y != 0) out.PushAttribute("y", formatNumber(print.y).c_str());
    out.CloseElement();
  }
  out.CloseElement();
}

}  // namespace

void writePanelSet(const PanelSet& set, const std::filesystem::path& path) {
  tinyxml2::XMLPrinter out;
  out.PushHeader(false, true);
  out.OpenElement("panels");
  out.PushAttribute("format", "gamecomic-panels");
  out.PushAttribute("version", kPanelsFormatVersion);
  out.PushAttribute("title", set.title.c_str());
  out.PushAttribute("session", set.session.c_str());
  out.PushAttribute("map", set.map.c_str());
  if (!set.levelName.empty()) out.PushAttribute("level-name", set.levelName.c_str());
  out.PushAttribute("pov", set.pov.c_str());
  out.PushAttribute("pov-name", set.povName.c_str());
  out.PushAttribute("lod", set.levelOfDetail);
  out.PushAttribute("style", set.style.c_str());
  if (!set.date.empty()) out.PushAttribute("date", set.date.c_str());
  for (const auto& scene : set.scenes) {
    out.OpenElement("scene");
    out.PushAttribute("title", scene.title.c_str());
    out.PushAttribute("zone", scene.zone.c_str());
    if (!scene.zoneName.empty()) out.PushAttribute("zone-name", scene.zoneName.c_str());
    out.PushAttribute("start", scene.startTick);
    out.PushAttribute("end", scene.endTick);
    out.CloseElement();
  }
  for (const auto& member : set.cast) {
    out.OpenElement("character");
    out.PushAttribute("id", member.id.c_str());
    out.PushAttribute("role", member.role.c_str());
    out.PushAttribute("name", member.name.c_str());
    if (member.until >= 0) out.PushAttribute("until", member.until);
    out.CloseElement();
  }
  for (const auto& panel : set.panels) writePanel(out, panel, "panel");
  if (set.cover) writePanel(out, *set.cover, "cover");
  out.CloseElement();
  writeFileAtomically(path, std::string_view(out.CStr(), static_cast<size_t>(out.CStrSize() - 1)));
}

}  // namespace gamecomic
