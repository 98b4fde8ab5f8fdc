#include "log/summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

namespace gamecomic {
namespace {

std::string counts(const std::map<std::string, long>& byName) {
  std::string out;
  for (const auto& [name, count] : byName) {
    out += fmt::format("{}{} {}", out.empty() ? "" : ", ", count, name);
  }
  return out.empty() ? "none" : out;
}

}  // namespace

std::string summarizeSession(const Session& session) {
  std::map<std::string, long> entitiesByClass;
  for (const Entity& entity : session.entities) ++entitiesByClass[entity.entityClass];
  std::map<std::string, long> eventsByKind;
  long changes = 0;
  for (const Tick& tick : session.ticks) {
    for (const Event& event : tick.events) ++eventsByKind[event.kind];
    changes += static_cast<long>(tick.changes.size());
  }
  std::string zones;
  constexpr size_t kZonesListed = 12;
  for (size_t i = 0; i < std::min(session.zones.size(), kZonesListed); ++i) {
    const Zone& zone = session.zones[i];
    zones += fmt::format("{}{} ({}{})", zones.empty() ? "" : ", ", zone.id, zone.name,
                         zone.outdoor ? ", outdoors" : "");
  }
  if (session.zones.size() > kZonesListed)
    zones += fmt::format(", and {} more", session.zones.size() - kZonesListed);
  std::string out = fmt::format("{}: a valid session log\n", session.source);
  out += fmt::format("world:    {} {} in {}\n", session.world.engine, session.world.map,
                     session.world.wad);
  out += fmt::format("time:     {} ticks at {} a second, {:.1f} s ({} ticks logged, {} changes)\n",
                     session.lastTick(), session.tickrate, session.seconds(), session.ticks.size(),
                     changes);
  out += fmt::format("entities: {} ({})\n", session.entities.size(), counts(entitiesByClass));
  long events = 0;
  for (const auto& [kind, count] : eventsByKind) events += count;
  out += fmt::format("events:   {} ({})\n", events, counts(eventsByKind));
  out += fmt::format("zones:    {}{}{}\n", session.zones.size(), zones.empty() ? "" : ": ", zones);
  return out;
}

}  // namespace gamecomic
