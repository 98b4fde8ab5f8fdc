#include "log/writer.h"

#include <tinyxml2.h>

#include "core/atomic_file.h"
#include "core/text.h"

namespace gamecomic {
namespace {

// XML 1.0 cannot hold most control characters, even escaped; they become spaces.
std::string xmlSafe(const std::string& text) {
  std::string out = text;
  for (char& c : out) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 && c != '\t' && c != '\n' && c != '\r') c = ' ';
  }
  return out;
}

class LogPrinter {
 public:
  explicit LogPrinter(const Session& session) : session_(session), printer_(nullptr, false) {}

  std::string print() {
    printer_.PushDeclaration("xml version=\"1.0\" encoding=\"UTF-8\"");
    printer_.OpenElement("gamelog");
    text("format", "gamecomic-log");
    number("version", kLogFormatVersion);
    number("tickrate", session_.tickrate);
    if (!session_.date.empty()) text("date", session_.date);
    printer_.OpenElement("world");
    text("engine", session_.world.engine);
    text("wad", session_.world.wad);
    if (!session_.world.wadSha1.empty()) text("wad-sha1", session_.world.wadSha1);
    text("map", session_.world.map);
    printer_.CloseElement();
    for (const Zone& zone : session_.zones) {
      printer_.OpenElement("zone");
      text("id", zone.id);
      if (zone.name != zone.id) text("name", zone.name);
      if (zone.outdoor) number("outdoor", 1);
      printer_.CloseElement();
    }
    for (const Entity& entity : session_.entities) {
      if (entity.spawnTick == 0) printEntity(entity);
    }
    for (const Tick& tick : session_.ticks) {
      printer_.OpenElement("tick");
      number("t", tick.t);
      for (const int spawned : tick.spawned) printEntity(session_.entities[spawned]);
      for (const Change& change : tick.changes) printChange(change);
      for (const Event& event : tick.events) printEvent(event);
      printer_.CloseElement();
    }
    printer_.CloseElement();
    return std::string(printer_.CStr(), printer_.CStrSize() - 1);
  }

 private:
  void text(const char* name, const std::string& value) {
    printer_.PushAttribute(name, xmlSafe(value).c_str());
  }
  void number(const char* name, double value) {
    printer_.PushAttribute(name, formatNumber(value).c_str());
  }

  void printEntity(const Entity& entity) {
    const EntityState& state = entity.initial;
    printer_.OpenElement("entity");
    text("id", entity.id);
    text("class", entity.entityClass);
    if (!entity.kind.empty()) text("kind", entity.kind);
    if (entity.name != entity.id) text("name", entity.name);
    if (!entity.color.empty()) text("color", entity.color);
    number("x", state.x);
    number("y", state.y);
    number("z", state.z);
    number("angle", state.angle);
    number("health", state.health);
    number("armor", state.armor);
    if (!state.weapon.empty()) text("weapon", state.weapon);
    if (state.zone >= 0) text("zone", session_.zones[state.zone].id);
    if (!state.present) number("present", 0);
    if (state.shielded) number("shielded", 1);
    printer_.CloseElement();
  }

  void printChange(const Change& change) {
    printer_.OpenElement("set");
    text("e", session_.entities[change.entity].id);
    const EntityState& v = change.values;
    if (change.has(Attribute::kX)) number("x", v.x);
    if (change.has(Attribute::kY)) number("y", v.y);
    if (change.has(Attribute::kZ)) number("z", v.z);
    if (change.has(Attribute::kAngle)) number("angle", v.angle);
    if (change.has(Attribute::kHealth)) number("health", v.health);
    if (change.has(Attribute::kArmor)) number("armor", v.armor);
    if (change.has(Attribute::kWeapon)) text("weapon", v.weapon);
    if (change.has(Attribute::kZone)) text("zone", session_.zones[v.zone].id);
    if (change.has(Attribute::kPresent)) number("present", v.present ? 1 : 0);
    if (change.has(Attribute::kShielded)) number("shielded", v.shielded ? 1 : 0);
    printer_.CloseElement();
  }

  void printEvent(const Event& event) {
    printer_.OpenElement("event");
    text("kind", event.kind);
    text("a", session_.entities[event.a].id);
    if (event.b >= 0) text("b", session_.entities[event.b].id);
    if (event.on) number("on", *event.on ? 1 : 0);
    if (event.zone >= 0) text("zone", session_.zones[event.zone].id);
    if (event.from >= 0) text("from", session_.zones[event.from].id);
    if (!event.via.empty()) text("via", event.via);
    if (!event.weapon.empty()) text("weapon", event.weapon);
    if (event.damage) number("damage", *event.damage);
    if (!event.text.empty()) text("text", event.text);
    for (const auto& [name, value] : event.extra) text(name.c_str(), value);
    printer_.CloseElement();
  }

  const Session& session_;
  tinyxml2::XMLPrinter printer_;
};

}  // namespace

void writeSession(const Session& session, std::ostream& out) {
  const std::string xml = LogPrinter(session).print();
  out.write(xml.data(), static_cast<std::streamsize>(xml.size()));
}

void writeSessionFile(const Session& session, const std::filesystem::path& path) {
  writeFileAtomically(path, LogPrinter(session).print());
}

}  // namespace gamecomic
