#include "log/replay.h"

#include <algorithm>
#include <cassert>

namespace gamecomic {

std::vector<EntityState> initialState(const Session& session) {
  std::vector<EntityState> state;
  state.reserve(session.entities.size());
  for (const Entity& entity : session.entities) {
    EntityState initial = entity.initial;
    if (entity.spawnTick > 0) initial.present = false;
    state.push_back(std::move(initial));
  }
  return state;
}

void applyTick(const Session& session, const Tick& tick, std::vector<EntityState>& state) {
  for (const int spawned : tick.spawned) state[spawned] = session.entities[spawned].initial;
  for (const Change& change : tick.changes) change.applyTo(state[change.entity]);
}

Replay::Replay(const Session& session, int interval)
    : session_(session), interval_(std::max(1, interval)) {
  std::vector<EntityState> state = initialState(session);
  keyframes_.push_back(state);
  for (size_t i = 0; i < session.ticks.size(); ++i) {
    applyTick(session, session.ticks[i], state);
    if ((i + 1) % static_cast<size_t>(interval_) == 0) keyframes_.push_back(state);
  }
}

std::vector<EntityState> Replay::stateAt(int t) const {
  std::vector<EntityState> out;
  stateAt(t, out);
  return out;
}

void Replay::stateAt(int t, std::vector<EntityState>& out) const {
  const auto& ticks = session_.ticks;
  // How many logged ticks have happened by t.
  const size_t done = static_cast<size_t>(
      std::upper_bound(ticks.begin(), ticks.end(), t,
                       [](int value, const Tick& tick) { return value < tick.t; }) -
      ticks.begin());
  const size_t keyframe = done / static_cast<size_t>(interval_);
  assert(keyframe < keyframes_.size());
  out = keyframes_[keyframe];
  for (size_t i = keyframe * static_cast<size_t>(interval_); i < done; ++i)
    applyTick(session_, ticks[i], out);
}

}  // namespace gamecomic
