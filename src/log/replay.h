// The state of the world at any tick, rebuilt from tick 0 plus the changes (paper §4).
//
// Keyframes of the full state every `interval` ticks of the log make a query at a random tick
// cost at most `interval` steps, not a replay from the start.
#pragma once

#include <vector>

#include "log/session.h"

namespace gamecomic {

// Applies one tick's spawns and changes to a state vector (one entry per entity).
void applyTick(const Session& session, const Tick& tick, std::vector<EntityState>& state);

// The state before anything happened: initial entities present, later ones absent.
std::vector<EntityState> initialState(const Session& session);

class Replay {
 public:
  // REQUIRES: session outlives the Replay. interval: ticks of the log between keyframes.
  explicit Replay(const Session& session, int interval = 64);

  // The state of every entity after all ticks <= t (t may fall between logged ticks).
  std::vector<EntityState> stateAt(int t) const;
  // Same, reusing the caller's vector.
  void stateAt(int t, std::vector<EntityState>& out) const;

 private:
  const Session& session_;
  int interval_;
  std::vector<std::vector<EntityState>> keyframes_;  // keyframes_[k]: after ticks[k*interval-1]
};

}  // namespace gamecomic
