#include "log/reader.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <pugixml.hpp>
#include <string_view>
#include <unordered_map>

#include "core/atomic_file.h"
#include "core/text.h"
#include "core/xml_fields.h"
#include "log/player_colors.h"

namespace gamecomic {
namespace {

constexpr long long kMaxFileBytes = 4LL << 30;  // a log beyond 4 GiB is refused up front

using Node = pugi::xml_node;

// Lines of the file by the offset of their first byte, for the line of an element (pugixml
// gives offsets).
class LineIndex {
 public:
  explicit LineIndex(const std::string& text) {
    for (size_t at = text.find('\n'); at != std::string::npos; at = text.find('\n', at + 1))
      newlines_.push_back(at);
  }
  // Elements are asked for in file order, so the search starts where the last one ended.
  int lineAt(ptrdiff_t offset) const {
    if (offset < 0) return 0;
    const auto at = static_cast<size_t>(offset);
    if (hint_ > 0 && newlines_[hint_ - 1] >= at) hint_ = 0;  // an earlier place: start over
    while (hint_ < newlines_.size() && newlines_[hint_] < at) ++hint_;
    return 1 + static_cast<int>(hint_);
  }
  int lineOf(const Node& node) const { return lineAt(node.offset_debug()); }

 private:
  std::vector<size_t> newlines_;
  mutable size_t hint_ = 0;  // newlines before the last offset asked for
};

const std::vector<std::string> kPassageKinds = {"door",    "stairs",  "lift",
                                                "outdoor", "opening", "teleport"};

// Walks one element's attributes: each is claimed by name, and any left unclaimed is an error.
class Attributes {
 public:
  // An attribute written twice is not well-formed XML (pugixml does not look).
  Attributes(const Node& element, const std::string& file, const LineIndex& lines)
      : element_(element), file_(file), line_(lines.lineOf(element)) {
    for (pugi::xml_attribute a = element.first_attribute(); a; a = a.next_attribute()) {
      for (pugi::xml_attribute b = a.next_attribute(); b; b = b.next_attribute()) {
        if (std::strcmp(a.name(), b.name()) == 0) {
          fail(std::string("malformed XML: an attribute here is repeated: '") + a.name() +
               "' in <" + element.name() + ">");
        }
      }
    }
  }

  LogLine line() const { return LogLine{line_}; }
  FileLoc loc() const { return FileLoc{file_, line_}; }

  [[noreturn]] void fail(const std::string& message) const { throw InputError(loc(), message); }

  // name must be a string literal: only the pointer is kept.
  const char* find(const char* name) {
    if (claimedCount_ < kMaxClaimed) claimed_[claimedCount_++] = name;
    // The text itself was checked with the whole file (checkedXmlText).
    const pugi::xml_attribute attribute = element_.attribute(name);
    return attribute ? attribute.value() : nullptr;
  }
  std::string required(const char* name) {
    const char* value = find(name);
    if (!value) fail(std::string("missing attribute '") + name + "' in <" + element_.name() + ">");
    return value;
  }
  std::string text(const char* name, const std::string& fallback = "") {
    const char* value = find(name);
    return value ? std::string(value) : fallback;
  }
  double number(const char* name, const char* value) const {
    const auto parsed = parseFiniteNumber(value);
    if (!parsed) fail(badValue(name, value, "a finite number"));
    return *parsed;
  }
  std::optional<double> number(const char* name) {
    const char* value = find(name);
    if (!value) return std::nullopt;
    return number(name, value);
  }
  long long integer(const char* name, const char* value, long long min, long long max) const {
    const auto parsed = parseInteger(value);
    if (!parsed || *parsed < min || *parsed > max) {
      fail(badValue(name, value,
                    "a whole number from " + std::to_string(min) + " to " + std::to_string(max)));
    }
    return *parsed;
  }
  // A place on the map: a number within the documented range.
  double coordinate(const char* name, const char* value) const {
    const auto parsed = parseFiniteNumber(value);
    if (!parsed || std::fabs(*parsed) > kLogCoordinateLimit) {
      fail(badValue(name, value,
                    "a number of map units from -" + formatNumber(kLogCoordinateLimit) + " to " +
                        formatNumber(kLogCoordinateLimit)));
    }
    return *parsed;
  }
  std::optional<double> coordinate(const char* name) {
    const char* value = find(name);
    if (!value) return std::nullopt;
    return coordinate(name, value);
  }
  std::optional<long long> integer(const char* name, long long min, long long max) {
    const char* value = find(name);
    if (!value) return std::nullopt;
    return integer(name, value, min, max);
  }
  bool flag(const char* name, const char* value) const {
    const std::string_view text(value);
    if (text == "1") return true;
    if (text == "0") return false;
    fail(badValue(name, value, "0 or 1"));
  }
  std::optional<bool> flag(const char* name) {
    const char* value = find(name);
    if (!value) return std::nullopt;
    return flag(name, value);
  }
  // Throws for the first attribute nobody claimed.
  void rejectUnclaimed() const {
    for (const pugi::xml_attribute attribute : element_.attributes()) {
      if (!isClaimed(attribute.name())) {
        fail(std::string("unknown attribute '") + attribute.name() + "' in <" + element_.name() +
             ">" + didYouMean(attribute.name(), claimedNames()));
      }
    }
  }
  // The attributes nobody claimed, for open elements.
  std::map<std::string, std::string> unclaimed() const {
    std::map<std::string, std::string> out;
    for (const pugi::xml_attribute attribute : element_.attributes()) {
      if (!isClaimed(attribute.name())) out.emplace(attribute.name(), attribute.value());
    }
    return out;
  }

  std::string badValue(const char* name, const char* value, const std::string& expected) const {
    return std::string("attribute '") + name + "' of <" + element_.name() + "> must be " +
           expected + ", not '" + value + "'";
  }

 private:
  static constexpr int kMaxClaimed = 24;

  bool isClaimed(std::string_view name) const {
    for (int i = 0; i < claimedCount_; ++i) {
      if (name == claimed_[i]) return true;
    }
    return false;
  }
  std::vector<std::string> claimedNames() const { return {claimed_, claimed_ + claimedCount_}; }

  const Node element_;
  const std::string& file_;
  int line_ = 0;
  const char* claimed_[kMaxClaimed] = {};
  int claimedCount_ = 0;
};

double normalizedAngle(double degrees) {
  double angle = std::fmod(degrees, 360.0);
  if (angle < 0) angle += 360.0;
  if (angle >= 360.0) angle = 0;
  return angle == 0 ? 0 : angle;  // no -0
}

class SessionParser {
 public:
  SessionParser(std::string file, const LogLimits& limits)
      : file_(std::move(file)), limits_(limits) {}

  Session parse(const std::string& text) {
    if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
      throw InputError({file_, 0}, "the file is empty, not a session log");
    }
    std::string converted;
    const std::string& bytes = checkedXmlText(text, converted, file_);
    lines_ = LineIndex(bytes);
    pugi::xml_document document;
    // Entities and character references decoded, line ends normalized, attribute values as
    // written; DOCTYPE and CDATA kept only to be refused; comments and PIs dropped.
    const unsigned options =
        pugi::parse_escapes | pugi::parse_eol | pugi::parse_doctype | pugi::parse_cdata;
    const pugi::xml_parse_result result =
        document.load_buffer(bytes.data(), bytes.size(), options, pugi::encoding_utf8);
    if (!result) {
      throw InputError({file_, lines_.lineAt(result.offset)},
                       std::string("malformed XML: ") + parseErrorText(result.status));
    }
    Node root;
    for (Node node = document.first_child(); node; node = node.next_sibling()) {
      if (node.type() == pugi::node_doctype) {
        fail(node, "a DOCTYPE or other declaration; this format has none (no DTD, no entities)");
      }
      if (node.type() != pugi::node_element) fail(node, "text outside the root element");
      if (root) {
        fail(node, std::string("a second root element <") + node.name() + ">, after <" +
                       root.name() + ">; a file holds one");
      }
      root = node;
    }
    if (!root) throw InputError({file_, 0}, "no root element");
    return parseRoot(root);
  }

 private:
  [[noreturn]] void fail(const Node& node, const std::string& message) const {
    throw InputError({file_, lines_.lineOf(node)}, message);
  }

  static const char* parseErrorText(pugi::xml_parse_status status) {
    switch (status) {
      case pugi::status_end_element_mismatch:
        return "an element is closed by the wrong tag here, or not closed";
      case pugi::status_bad_start_element:
        return "an element that starts here is cut off or badly formed";
      case pugi::status_bad_attribute:
        return "an attribute here is badly formed (unquoted, unterminated or repeated)";
      case pugi::status_bad_end_element:
        return "an end tag here is badly formed";
      case pugi::status_bad_pcdata:
        return "text here is badly formed";
      case pugi::status_bad_cdata:
        return "a CDATA section here is not closed";
      case pugi::status_bad_comment:
        return "a comment here is not closed";
      case pugi::status_bad_doctype:
        return "a DOCTYPE here is badly formed";
      case pugi::status_bad_pi:
        return "the XML declaration or a processing instruction here is badly formed";
      case pugi::status_no_document_element:
        return "the document holds no element";
      default:
        return "the XML cannot be parsed";
    }
  }

  // An element among the children of parent, or an error for text or CDATA there.
  void requireElement(const Node& node, const Node& parent) const {
    if (node.type() == pugi::node_element) return;
    fail(node, std::string(node.type() == pugi::node_cdata ? "CDATA" : "text") + " inside <" +
                   parent.name() + ">; this format keeps everything in attributes");
  }

  Session parseRoot(const Node& root) {
    if (std::string_view(root.name()) != "gamelog") {
      fail(root, std::string("the root element is <") + root.name() + ">, not <gamelog>");
    }
    Attributes attributes(root, file_, lines_);
    const std::string format = attributes.required("format");
    if (format != "gamecomic-log") {
      attributes.fail("format is '" + format + "', not 'gamecomic-log'");
    }
    const char* versionText = attributes.find("version");
    if (!versionText) attributes.fail("missing attribute 'version' in <gamelog>");
    const long long version = attributes.integer("version", versionText, 0, 1'000'000);
    if (version != kLogFormatVersion) {
      attributes.fail("log format version " + std::to_string(version) +
                      " is not supported (this "
                      "program reads version " +
                      std::to_string(kLogFormatVersion) + ")");
    }
    session_.source = file_;
    session_.tickrate = static_cast<int>(attributes.integer("tickrate", 1, 1000).value_or(35));
    session_.date = attributes.text("date");
    if (!session_.date.empty() && !isIsoDate(session_.date))
      attributes.fail("date '" + session_.date + "' is not YYYY-MM-DD or YYYY-MM-DDThh:mm:ss");
    attributes.rejectUnclaimed();

    // Zones and entities come in any order among themselves: the zones first, so that an
    // entity may name a zone declared after it.
    for (Node child = root.first_child(); child; child = child.next_sibling()) {
      requireElement(child, root);
      const std::string_view name = child.name();
      if (name == "tick") break;
      if (name == "zone") parseZone(child);
    }
    bool haveWorld = false;
    bool seenOther = false;
    bool inTicks = false;
    for (Node child = root.first_child(); child; child = child.next_sibling()) {
      requireElement(child, root);
      const std::string_view name = child.name();
      if (name == "world") {
        if (haveWorld) fail(child, "a second <world>; a log has exactly one");
        if (seenOther) fail(child, "<world> must come first, before zones, entities and ticks");
        parseWorld(child);
        haveWorld = true;
        continue;
      }
      seenOther = true;
      if (name == "zone") {
        if (inTicks) fail(child, "<zone> after the first <tick>; zones come before ticks");
      } else if (name == "entity") {
        if (inTicks)
          fail(child,
               "<entity> after the first <tick>; later entities go inside the <tick> where they "
               "appear");
        parseEntity(child, 0);
      } else if (name == "tick") {
        if (!haveWorld) fail(child, "<tick> before <world>");
        inTicks = true;
        parseTick(child);
      } else {
        fail(child, std::string("unknown element <") + child.name() + "> in <gamelog>" +
                        didYouMean(child.name(), {"world", "zone", "entity", "tick"}));
      }
    }
    if (!haveWorld) fail(root, "no <world> element: the log must say which map it was played on");
    return std::move(session_);
  }

  void parseWorld(const Node& element) {
    Attributes attributes(element, file_, lines_);
    session_.world.engine = attributes.required("engine");
    if (session_.world.engine != "doom") {
      attributes.fail(
          "engine '" + session_.world.engine +
          "' is not one this program draws; it renders Doom-format maps (engine=\"doom\")");
    }
    session_.world.wad = attributes.required("wad");
    session_.world.wadSha1 = attributes.text("wad-sha1");
    const std::string& sha1 = session_.world.wadSha1;
    if (!sha1.empty() && (sha1.size() != 40 ||
                          sha1.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)) {
      attributes.fail("wad-sha1 '" + sha1 + "' is not a SHA-1 (40 hex digits)");
    }
    session_.world.map = attributes.required("map");
    if (session_.world.map.empty()) attributes.fail("map is empty: name the map, MAP01 or E1M1");
    if (session_.world.wad.empty()) attributes.fail("wad is empty: name the WAD, freedoom2.wad");
    session_.world.loc = attributes.line();
    attributes.rejectUnclaimed();
    rejectChildren(element);
  }

  void parseZone(const Node& element) {
    Attributes attributes(element, file_, lines_);
    Zone zone;
    zone.id = attributes.required("id");
    zone.name = attributes.text("name", zone.id);
    zone.outdoor = attributes.flag("outdoor").value_or(false);
    zone.loc = attributes.line();
    attributes.rejectUnclaimed();
    rejectChildren(element);
    if (zoneIndex_.count(zone.id)) attributes.fail("duplicate zone id '" + zone.id + "'");
    if (static_cast<long>(session_.zones.size()) >= limits_.maxZones) {
      attributes.fail("more than " + std::to_string(limits_.maxZones) + " zones");
    }
    zoneIndex_.emplace(zone.id, static_cast<int>(session_.zones.size()));
    session_.zones.push_back(std::move(zone));
  }

  int zoneReference(Attributes& attributes, const char* name, const char* value) const {
    const auto found = zoneIndex_.find(value);
    if (found == zoneIndex_.end()) {
      attributes.fail(std::string("attribute '") + name + "' names unknown zone '" + value + "'");
    }
    return found->second;
  }

  int entityReference(Attributes& attributes, const char* name, const char* value) const {
    const auto found = entityIndex_.find(value);
    if (found == entityIndex_.end()) {
      attributes.fail(std::string("attribute '") + name + "' names unknown entity '" + value + "'");
    }
    return found->second;
  }

  void parseEntity(const Node& element, int tick) {
    Attributes attributes(element, file_, lines_);
    Entity entity;
    entity.id = attributes.required("id");
    entity.entityClass = attributes.required("class");
    entity.kind = attributes.text("kind");
    entity.name = attributes.text("name", entity.id);
    entity.color = attributes.text("color");
    if (!entity.color.empty() && !playerColorNamed(entity.color)) {
      const std::vector<std::string> colors = playerColorNames();
      attributes.fail(
          attributes.badValue("color", entity.color.c_str(), "one of " + join(colors, ", ")) +
          didYouMean(entity.color, colors));
    }
    entity.spawnTick = tick;
    EntityState& state = entity.initial;
    state.x = attributes.coordinate("x").value_or(0);
    state.y = attributes.coordinate("y").value_or(0);
    state.z = attributes.coordinate("z").value_or(0);
    state.angle = normalizedAngle(attributes.number("angle").value_or(0));
    state.health =
        static_cast<int>(attributes.integer("health", -1'000'000, 1'000'000).value_or(0));
    state.armor = static_cast<int>(attributes.integer("armor", 0, 1'000'000).value_or(0));
    state.weapon = attributes.text("weapon");
    if (const char* zone = attributes.find("zone"))
      state.zone = zoneReference(attributes, "zone", zone);
    state.present = attributes.flag("present").value_or(true);
    state.shielded = attributes.flag("shielded").value_or(false);
    entity.loc = attributes.line();
    attributes.rejectUnclaimed();
    rejectChildren(element);
    if (entity.id.empty()) attributes.fail("empty entity id");
    if (entityIndex_.count(entity.id)) attributes.fail("duplicate entity id '" + entity.id + "'");
    if (static_cast<long>(session_.entities.size()) >= limits_.maxEntities) {
      attributes.fail("more than " + std::to_string(limits_.maxEntities) + " entities");
    }
    entityIndex_.emplace(entity.id, static_cast<int>(session_.entities.size()));
    session_.entities.push_back(std::move(entity));
  }

  void parseTick(const Node& element) {
    Attributes attributes(element, file_, lines_);
    const char* value = attributes.find("t");
    if (!value) attributes.fail("missing attribute 't' in <tick>");
    const int t = static_cast<int>(attributes.integer("t", value, 1, 1'000'000'000));
    attributes.rejectUnclaimed();
    if (t <= session_.lastTick()) {
      attributes.fail("tick " + std::to_string(t) + " does not come after tick " +
                      std::to_string(session_.lastTick()) + "; ticks must strictly increase");
    }
    if (t / static_cast<double>(session_.tickrate) > limits_.maxSeconds) {
      attributes.fail(
          "tick " + std::to_string(t) + " is " +
          formatNumber(std::round(t / static_cast<double>(session_.tickrate) / 36) / 100) +
          " hours into the session; the longest session this program reads is " +
          formatNumber(limits_.maxSeconds / 3600.0) + " hours");
    }
    if (t > limits_.maxLastTick) {
      const double minutes = limits_.maxLastTick / static_cast<double>(session_.tickrate) / 60;
      attributes.fail("tick " + std::to_string(t) + " is beyond tick " +
                      std::to_string(limits_.maxLastTick) +
                      ", the last this program reads whatever the tick rate (at this log's " +
                      std::to_string(session_.tickrate) + " ticks a second, a session of " +
                      formatNumber(std::round(minutes * 10) / 10) + " minutes)");
    }
    if (static_cast<long>(session_.ticks.size()) >= limits_.maxTicks) {
      attributes.fail("more than " + std::to_string(limits_.maxTicks) + " ticks");
    }
    Tick& tick = session_.ticks.emplace_back();
    tick.t = t;
    tick.loc = attributes.line();
    size_t sets = 0, events = 0;
    for (Node child = element.first_child(); child; child = child.next_sibling()) {
      requireElement(child, element);
      const char first = child.name()[0];
      sets += first == 's';
      events += first == 'e';
    }
    tick.changes.reserve(sets);
    tick.events.reserve(events);
    for (Node child = element.first_child(); child; child = child.next_sibling()) {
      const std::string_view name = child.name();
      if (name == "set") {
        tick.changes.push_back(parseSet(child));
      } else if (name == "event") {
        tick.events.push_back(parseEvent(child));
      } else if (name == "entity") {
        parseEntity(child, t);
        tick.spawned.push_back(static_cast<int>(session_.entities.size()) - 1);
      } else {
        fail(child, std::string("unknown element <") + child.name() + "> in <tick>" +
                        didYouMean(child.name(), {"set", "event", "entity"}));
      }
    }
  }

  Change parseSet(const Node& element) {
    Attributes attributes(element, file_, lines_);
    Change change;
    change.loc = attributes.line();
    for (const pugi::xml_attribute attribute : element.attributes()) {
      const std::string_view name = attribute.name();
      const char* value = attribute.value();
      EntityState& v = change.values;
      if (name == "e") {
        change.entity = entityReference(attributes, "e", value);
        continue;
      } else if (name == "x") {
        change.mark(Attribute::kX);
        v.x = attributes.coordinate("x", value);
      } else if (name == "y") {
        change.mark(Attribute::kY);
        v.y = attributes.coordinate("y", value);
      } else if (name == "z") {
        change.mark(Attribute::kZ);
        v.z = attributes.coordinate("z", value);
      } else if (name == "angle") {
        change.mark(Attribute::kAngle);
        v.angle = normalizedAngle(attributes.number("angle", value));
      } else if (name == "health") {
        change.mark(Attribute::kHealth);
        v.health = static_cast<int>(attributes.integer("health", value, -1'000'000, 1'000'000));
      } else if (name == "armor") {
        change.mark(Attribute::kArmor);
        v.armor = static_cast<int>(attributes.integer("armor", value, 0, 1'000'000));
      } else if (name == "weapon") {
        change.mark(Attribute::kWeapon);
        v.weapon = value;
      } else if (name == "zone") {
        change.mark(Attribute::kZone);
        v.zone = zoneReference(attributes, "zone", value);
      } else if (name == "present") {
        change.mark(Attribute::kPresent);
        v.present = attributes.flag("present", value);
      } else if (name == "shielded") {
        change.mark(Attribute::kShielded);
        v.shielded = attributes.flag("shielded", value);
      } else {
        attributes.fail(std::string("unknown attribute '") + attribute.name() + "' in <set>" +
                        didYouMean(name, {"e", "x", "y", "z", "angle", "health", "armor", "weapon",
                                          "zone", "present", "shielded"}));
      }
    }
    if (change.entity < 0) attributes.fail("missing attribute 'e' in <set>");
    if (change.changed == 0) attributes.fail("<set> changes nothing");
    rejectChildren(element);
    return change;
  }

  Event parseEvent(const Node& element) {
    Attributes attributes(element, file_, lines_);
    Event event;
    event.loc = attributes.line();
    event.kind = attributes.required("kind");
    if (event.kind.empty()) attributes.fail("empty event kind");
    event.a = entityReference(attributes, "a", attributes.required("a").c_str());
    if (const char* b = attributes.find("b")) event.b = entityReference(attributes, "b", b);
    event.on = attributes.flag("on");
    if (const char* zone = attributes.find("zone"))
      event.zone = zoneReference(attributes, "zone", zone);
    if (const char* from = attributes.find("from"))
      event.from = zoneReference(attributes, "from", from);
    event.via = attributes.text("via");
    if (!event.via.empty() &&
        std::find(kPassageKinds.begin(), kPassageKinds.end(), event.via) == kPassageKinds.end()) {
      attributes.fail(
          attributes.badValue("via", event.via.c_str(), "one of " + join(kPassageKinds, ", ")) +
          didYouMean(event.via, kPassageKinds));
    }
    event.weapon = attributes.text("weapon");
    event.damage = attributes.number("damage");
    event.text = attributes.text("text");
    const auto characters = std::count_if(event.text.begin(), event.text.end(),
                                          [](char c) { return (c & 0xc0) != 0x80; });
    if (characters > limits_.maxTextCharacters) {
      attributes.fail("its text is " + std::to_string(characters) +
                      " characters long; the longest this program letters is " +
                      std::to_string(limits_.maxTextCharacters) + " (split it over events)");
    }
    event.extra = attributes.unclaimed();
    if (event.kind == "enter" && event.zone < 0)
      attributes.fail("an 'enter' event needs the attribute 'zone'");
    rejectChildren(element);
    return event;
  }

  void rejectChildren(const Node& element) const {
    if (const Node child = element.first_child()) {
      requireElement(child, element);
      fail(child, std::string("<") + element.name() + "> cannot contain <" + child.name() + ">");
    }
  }

  std::string file_;
  LineIndex lines_{std::string()};
  LogLimits limits_;
  Session session_;
  std::unordered_map<std::string, int> entityIndex_;
  std::unordered_map<std::string, int> zoneIndex_;
};

}  // namespace

Session parseSession(const std::string& text, const std::string& name, const LogLimits& limits) {
  return SessionParser(name, limits).parse(text);
}

Session readSession(const std::filesystem::path& path, const LogLimits& limits) {
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (!error && static_cast<long long>(size) > kMaxFileBytes) {
    throw InputError({path.string(), 0}, "the file is " + std::to_string(size >> 20) +
                                             " MiB, more than a session log may be (4 GiB)");
  }
  return parseSession(readWholeFile(path), path.string(), limits);
}

}  // namespace gamecomic
