#include "director/story_fixture.h"

#include <algorithm>

namespace gamecomic::director::testing {

StoryFixture::StoryFixture(int lastTick) {
  session_.source = "fixture.xml";
  session_.world = {"doom", "freedoom2.wad", "", "MAP01", {}};
  session_.zones = {{"z1", "the courtyard", true, {}}, {"z2", "the armoury", false, {}}};
  entity("green", "player", "", 0, 0);
  entity("blue", "player", "", 64, 0);
  entity("m1", "monster", "imp", 300, 0);
  session_.entities[0].color = "green";
  session_.entities[1].color = "blue";
  tickAt(lastTick);  // the session lasts as long as the story
  story_.source = "fixture-scened.xml";
  story_.logPath = "fixture.xml";
  story_.pov = "green";
  story_.lastTick = lastTick;
  story_.eventFloor = 1;
  story_.thresholds = {40, 30, 20, 10};
  story_.smoothedLevel.assign(static_cast<size_t>(lastTick) + 1, 0.5);
  story_.interactionLevel = story_.smoothedLevel;
  story_.sceneSignal = story_.smoothedLevel;
}

StoryFixture& StoryFixture::entity(const std::string& id, const std::string& entityClass,
                                   const std::string& kind, double x, double y, int health) {
  Entity entity;
  entity.id = id;
  entity.entityClass = entityClass;
  entity.kind = kind;
  entity.name = entityClass == "player"
                    ? std::string(1, static_cast<char>(id[0] - 'a' + 'A')) + id.substr(1)
                    : id;
  entity.initial.x = x;
  entity.initial.y = y;
  entity.initial.health = health;
  entity.initial.zone = 0;
  entity.initial.weapon = entityClass == "player" ? "pistol" : "";
  session_.entities.push_back(entity);
  return *this;
}

Event& StoryFixture::kill(int t, const std::string& killer, const std::string& victim) {
  event(t, "kill", killer, victim);
  event(t, "die", victim, killer);
  std::vector<Event>& events = tickAt(t).events;
  return events[events.size() - 2];  // the kill, before the die
}

Tick& StoryFixture::tickAt(int t) {
  Tick& tick = ticks_[t];
  tick.t = t;
  return tick;
}

StoryFixture& StoryFixture::move(int t, const std::string& id, double x, double y) {
  Change change;
  change.entity = session_.findEntity(id);
  change.mark(Attribute::kX);
  change.mark(Attribute::kY);
  change.values.x = x;
  change.values.y = y;
  tickAt(t).changes.push_back(change);
  return *this;
}

Event& StoryFixture::event(int t, const std::string& kind, const std::string& a,
                           const std::string& b) {
  Event event;
  event.kind = kind;
  event.a = session_.findEntity(a);
  event.b = b.empty() ? -1 : session_.findEntity(b);
  Tick& tick = tickAt(t);
  tick.events.push_back(event);
  return tick.events.back();
}

StoryFixture& StoryFixture::say(int t, const std::string& a, const std::string& b,
                                const std::string& text) {
  event(t, "say", a, b).text = text;
  return *this;
}

StoryFixture& StoryFixture::bump(int start, int peak, int end, double height) {
  for (int t = start; t <= end; ++t) {
    const double rise = t <= peak ? static_cast<double>(t - start + 1) / (peak - start + 1)
                                  : static_cast<double>(end - t + 1) / (end - peak + 1);
    double& value = story_.smoothedLevel[static_cast<size_t>(t)];
    value = std::max(value, height * rise);
  }
  return *this;
}

StoryFixture& StoryFixture::scene(int start, int end, const std::string& zone,
                                  const std::vector<std::string>& others) {
  scener::Scene scene;
  scene.number = static_cast<int>(story_.scenes.size()) + 1;
  scene.start = start;
  scene.end = end;
  scene.level = 1;
  scene.zones = {zone};
  double weight = 10;
  for (const std::string& other : others) {
    scene.participants.push_back({other, weight});
    story_.interactions.push_back({"near", other, false, start, end, weight / 10});
    weight /= 2;
  }
  if (!story_.scenes.empty()) story_.cuts.push_back(start);
  story_.scenes.push_back(scene);
  return *this;
}

Session StoryFixture::session() const {
  Session session = session_;
  for (const auto& [t, tick] : ticks_)
    if (t > 0) session.ticks.push_back(tick);
  return session;
}

scener::ScenedStory StoryFixture::story() const { return story_; }

}  // namespace gamecomic::director::testing
