#include "planted.h"

namespace gamecomic::testing {

SessionBuilder::SessionBuilder() {
  session_.source = "planted.xml";
  session_.tickrate = 35;
  session_.world = {"doom", "freedoom2.wad", "", "MAP01", {}};
}

SessionBuilder& SessionBuilder::zone(const std::string& id) {
  session_.zones.push_back({id, "the " + id, false, LogLine{line_++}});
  return *this;
}

SessionBuilder& SessionBuilder::entity(const std::string& id, const std::string& entityClass,
                                       double x, double y, double z) {
  Entity entity;
  entity.id = id;
  entity.entityClass = entityClass;
  entity.name = id;
  entity.initial.x = x;
  entity.initial.y = y;
  entity.initial.z = z;
  entity.initial.health = 100;
  entity.initial.zone = session_.zones.empty() ? -1 : 0;
  entity.initial.weapon = entityClass == "player" ? "pistol" : "";
  entity.loc = LogLine{line_++};
  session_.entities.push_back(entity);
  return *this;
}

Tick& SessionBuilder::tickAt(int t) {
  Tick& tick = ticks_[t];
  tick.t = t;
  return tick;
}

SessionBuilder& SessionBuilder::move(int t, const std::string& id, double x, double y, double z) {
  Change change;
  change.entity = session_.findEntity(id);
  change.values.x = x;
  change.values.y = y;
  change.values.z = z;
  change.mark(Attribute::kX);
  change.mark(Attribute::kY);
  change.mark(Attribute::kZ);
  change.loc = LogLine{line_++};
  tickAt(t).changes.push_back(change);
  return *this;
}

SessionBuilder& SessionBuilder::event(int t, const std::string& kind, const std::string& a,
                                      const std::string& b, std::optional<bool> on) {
  Event event;
  event.kind = kind;
  event.a = session_.findEntity(a);
  event.b = b.empty() ? -1 : session_.findEntity(b);
  event.on = on;
  event.loc = LogLine{line_++};
  tickAt(t).events.push_back(event);
  return *this;
}

SessionBuilder& SessionBuilder::enter(int t, const std::string& id, const std::string& zone,
                                      const std::string& via) {
  const int entity = session_.findEntity(id);
  Change change;
  change.entity = entity;
  change.values.zone = session_.findZone(zone);
  change.mark(Attribute::kZone);
  change.loc = LogLine{line_++};
  Tick& tick = tickAt(t);
  tick.changes.push_back(change);
  Event event;
  event.kind = "enter";
  event.a = entity;
  event.zone = session_.findZone(zone);
  event.via = via;
  event.loc = LogLine{line_++};
  tick.events.push_back(event);
  return *this;
}

Session SessionBuilder::build(int lastTick) {
  Change turn;
  turn.entity = 0;
  turn.values.angle = 1;
  turn.mark(Attribute::kAngle);
  turn.loc = LogLine{line_++};
  tickAt(lastTick).changes.push_back(turn);
  Session session = session_;
  for (auto& [t, tick] : ticks_) {
    if (t > 0 && t <= lastTick) session.ticks.push_back(tick);
  }
  return session;
}

PlantedStory plantedFights() {
  SessionBuilder builder;
  builder.zone("hall").zone("yard").zone("cellar");
  builder.entity("green", "player", 0, 0).entity("blue", "player", 5000, 0);
  builder.entity("m1", "monster", 20000, 0)
      .entity("m2", "monster", 20000, 2000)
      .entity("m3", "monster", 20000, 4000);
  PlantedStory planted;
  planted.fights = {{35, 1085}, {1785, 2835}, {3535, 4585}};  // 30 s each, 20 s walks between
  planted.passages = {1435, 3185};
  const char* monsters[] = {"m1", "m2", "m3"};
  for (int f = 0; f < 3; ++f) {
    const auto [start, end] = planted.fights[f];
    const std::string monster = monsters[f];
    builder.move(start, monster, 150, 40);
    builder.event(start, "see", "green", monster, true);
    for (int t = start + 5; t < end; t += 45 + (t % 7)) builder.event(t, "shoot", "green", monster);
    for (int t = start + 20; t < end; t += 70 + (t % 11)) builder.event(t, "hit", monster, "green");
    builder.event(end, "see", "green", monster, false);
    builder.move(end, monster, 20000, 2000.0 * f);
  }
  // Blue fights m2 from afar (no proximity to green), at the same time as green.
  for (int t = planted.fights[1].first + 10; t < planted.fights[1].second; t += 40)
    builder.event(t, "shoot", "blue", "m2");
  builder.enter(planted.passages[0], "green", "yard", "door");
  builder.enter(planted.passages[1], "green", "cellar", "stairs");
  planted.session = builder.build(5285);
  return planted;
}

}  // namespace gamecomic::testing
