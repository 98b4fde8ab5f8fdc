#include "support/synthetic_log.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include "core/math.h"
#include "core/random.h"

namespace gamecomic::testing {

Session makeSyntheticSession(const SyntheticOptions& options) {
  Rng rng(options.seed);
  Session session;
  session.source = "synthetic.xml";
  session.world = {"doom", "freedoom2.wad", "", "MAP01", {}};
  for (int z = 0; z < options.zones; ++z) {
    session.zones.push_back({"z" + std::to_string(z), "room " + std::to_string(z), z % 4 == 0, {}});
  }
  const int players = std::min(2, options.entities);
  const int items = std::max(0, (options.entities - players) / 4);
  const int monsters = std::max(0, options.entities - players - items);
  const char* monsterKinds[] = {"imp", "zombieman", "demon", "shotgun guy"};
  auto addEntity = [&](std::string id, std::string entityClass, std::string kind) {
    Entity entity;
    entity.id = std::move(id);
    entity.entityClass = std::move(entityClass);
    entity.kind = std::move(kind);
    entity.name = entity.id;
    entity.initial.x = rng.uniform(0, 4000);
    entity.initial.y = rng.uniform(0, 4000);
    entity.initial.angle = std::floor(rng.uniform(0, 360));
    entity.initial.health = 100;
    entity.initial.zone = static_cast<int>(rng.uniformInt(0, options.zones - 1));
    session.entities.push_back(std::move(entity));
  };
  const char* colors[] = {"green", "blue"};
  for (int p = 0; p < players; ++p) {
    addEntity(p == 0 ? "green" : "blue", "player", "");
    session.entities.back().color = colors[p];
    session.entities.back().name = p == 0 ? "Green" : "Blue";
    session.entities.back().initial.weapon = "pistol";
  }
  for (int m = 0; m < monsters; ++m)
    addEntity("m" + std::to_string(m), "monster", monsterKinds[m % 4]);
  for (int i = 0; i < items; ++i) addEntity("i" + std::to_string(i), "item", "medikit");

  const int entityCount = static_cast<int>(session.entities.size());
  std::vector<double> heading(entityCount);
  for (int e = 0; e < entityCount; ++e) heading[e] = session.entities[e].initial.angle;
  std::vector<EntityState> state;
  for (const Entity& entity : session.entities) state.push_back(entity.initial);

  for (int t = 1; t <= options.ticks; ++t) {
    Tick tick;
    tick.t = t;
    for (int e = 0; e < players + monsters; ++e) {
      EntityState& s = state[e];
      if (!s.present) continue;
      // Walk in fits and starts, turning now and then: most movers change every tick.
      if (rng.chance(0.02)) heading[e] = std::floor(rng.uniform(0, 360));
      if (rng.chance(0.3)) continue;
      const double radians = gamecomic::radians(heading[e]);
      s.x = std::round(std::clamp(s.x + 8 * std::cos(radians), 0.0, 4000.0) * 100) / 100;
      s.y = std::round(std::clamp(s.y + 8 * std::sin(radians), 0.0, 4000.0) * 100) / 100;
      Change change;
      change.entity = e;
      change.mark(Attribute::kX);
      change.mark(Attribute::kY);
      if (s.angle != heading[e]) {
        s.angle = heading[e];
        change.mark(Attribute::kAngle);
      }
      change.values = s;
      tick.changes.push_back(std::move(change));
    }
    auto someone = [&] { return static_cast<int>(rng.uniformInt(0, players + monsters - 1)); };
    if (players + monsters >= 2) {
      for (int k = 0; k < 3; ++k) {
        const int a = someone();
        int b = someone();
        if (a == b) b = (b + 1) % (players + monsters);
        if (!state[a].present || !state[b].present) continue;
        const double roll = rng.uniform(0, 1);
        Event event;
        event.a = a;
        event.b = b;
        if (roll < 0.25) {
          event.kind = "see";
          event.on = rng.chance(0.5);
        } else if (roll < 0.55) {
          event.kind = "shoot";
          event.weapon = "pistol";
        } else if (roll < 0.8) {
          event.kind = "hit";
          event.damage = std::floor(rng.uniform(5, 25));
          Change hurt;
          hurt.entity = b;
          state[b].health = std::max(1, state[b].health - static_cast<int>(*event.damage));
          hurt.mark(Attribute::kHealth);
          hurt.values.health = state[b].health;
          tick.changes.push_back(std::move(hurt));
        } else if (roll < 0.9) {
          event.kind = "say";
          event.text = "Over here!";
        } else {
          event.kind = "enter";
          event.b = -1;
          event.from = state[a].zone;
          event.zone = static_cast<int>(rng.uniformInt(0, options.zones - 1));
          event.via = rng.chance(0.5) ? "door" : "stairs";
          state[a].zone = event.zone;
          Change moved;
          moved.entity = a;
          moved.mark(Attribute::kZone);
          moved.values.zone = event.zone;
          tick.changes.push_back(std::move(moved));
        }
        tick.events.push_back(std::move(event));
      }
    }
    if (!tick.changes.empty() || !tick.events.empty()) session.ticks.push_back(std::move(tick));
  }
  return session;
}

Entity entityAt(const std::string& id, const std::string& entityClass, double x, double y,
                double angle) {
  Entity entity;
  entity.id = id;
  entity.name = id;
  if (!entity.name.empty()) entity.name[0] = static_cast<char>(std::toupper(entity.name[0]));
  entity.entityClass = entityClass;
  entity.kind = entityClass == "monster" ? "imp" : "";
  entity.initial.x = x;
  entity.initial.y = y;
  entity.initial.angle = angle;
  entity.initial.health = 100;
  return entity;
}

}  // namespace gamecomic::testing
