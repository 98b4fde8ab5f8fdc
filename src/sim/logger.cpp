// The Logger: what each tic's state changes in the session log.
#include "sim/logger.h"

#include <cmath>

#include "sim/angles.h"

namespace gamecomic::sim {

int Logger::addEntity(Entity entity) {
  if (entity.name.empty()) entity.name = entity.id;
  session_.entities.push_back(std::move(entity));
  logged_.push_back(session_.entities.back().initial);
  return static_cast<int>(session_.entities.size()) - 1;
}

int Logger::spawn(int tick, Entity entity) {
  entity.spawnTick = tick;
  const int index = addEntity(std::move(entity));
  pending_.spawned.push_back(index);
  return index;
}

void Logger::beginTick(int t) {
  if (!pending_.changes.empty() || !pending_.events.empty() || !pending_.spawned.empty()) flush();
  pending_ = Tick{};
  pending_.t = t;
}

Event& Logger::event(std::string kind, int a, int b) {
  Event& event = pending_.events.emplace_back();
  event.kind = std::move(kind);
  event.a = a;
  event.b = b;
  return event;
}

void Logger::update(int entity, EntityState state) {
  // The log keeps a tenth of a unit and whole degrees; smaller moves are not news.
  state.x = std::round(state.x * 10) / 10;
  state.y = std::round(state.y * 10) / 10;
  state.z = std::round(state.z * 10) / 10;
  state.angle = normalized(std::round(state.angle));
  if (state.angle >= 360) state.angle = 0;
  EntityState& last = logged_[entity];
  Change change;
  change.entity = entity;
  if (state.present != last.present) change.mark(Attribute::kPresent);
  const bool moved = std::abs(state.x - last.x) >= 0.5 || std::abs(state.y - last.y) >= 0.5;
  if (moved && state.x != last.x) change.mark(Attribute::kX);
  if (moved && state.y != last.y) change.mark(Attribute::kY);
  if (std::abs(state.z - last.z) >= 0.5) change.mark(Attribute::kZ);
  if (std::abs(angleDelta(last.angle, state.angle)) >= 2) change.mark(Attribute::kAngle);
  if (state.health != last.health) change.mark(Attribute::kHealth);
  if (state.armor != last.armor) change.mark(Attribute::kArmor);
  if (state.weapon != last.weapon) change.mark(Attribute::kWeapon);
  if (state.zone != last.zone) change.mark(Attribute::kZone);
  if (state.shielded != last.shielded) change.mark(Attribute::kShielded);
  if (!change.changed) return;
  change.values = state;
  change.applyTo(last);
  pending_.changes.push_back(std::move(change));
}

void Logger::flush() {
  if (pending_.changes.empty() && pending_.events.empty() && pending_.spawned.empty()) return;
  session_.ticks.push_back(std::move(pending_));
  pending_ = Tick{};
}

}  // namespace gamecomic::sim
