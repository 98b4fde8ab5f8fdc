// The key beats of a point of view's story (kills, its death, weapons and power-ups picked up,
// lines said by it or to it), and which of them each level of detail tells.
#pragma once

#include <cstddef>
#include <set>
#include <vector>

#include "log/session.h"
#include "scener/scened.h"

namespace gamecomic::director {

// One event of the session with its tick, in log order.
struct Occurrence {
  int tick = 0;
  const Event* event = nullptr;
  size_t order = 0;  // place in the log, for ties and for "used"
};

bool isKeyBeat(const Session& session, int pov, const Event& event);

// The key beats a level tells: every one at the detailed level; below it, the strongest of
// each of highlightWindows * 2^(level - 1) equal stretches from the first beat to the last.
// A stretch is two of the next level's, so each level tells what the level below tells, and
// the highlights are spread over the whole session.
// occurrences: every event of the session, in log order.
std::set<size_t> beatsForLevel(const Session& session, const scener::ScenedStory& story, int pov,
                               const std::vector<Occurrence>& occurrences, int level,
                               int highlightWindows);

}  // namespace gamecomic::director
