// The key beats of a point of view's story (kills, its death, weapons and power-ups picked up,
// lines said by it or to it), which of them each level of detail tells, and how the shots of a
// fight that ends in a kill are told.
#pragma once

#include <cstddef>
#include <set>
#include <vector>

#include "director/directing.h"
#include "log/session.h"
#include "scener/scened.h"

namespace gamecomic::director {

// One event of the session with its tick, in log order.
struct Occurrence {
  int tick = 0;
  const Event* event = nullptr;
  size_t order = 0;  // place in the log, for ties and for "used"
};

// The occurrences from start to end (ticks, inclusive), in log order.
std::vector<const Occurrence*> occurrencesIn(const std::vector<Occurrence>& occurrences, int start,
                                             int end);

bool isKeyBeat(const Session& session, int pov, const Event& event);
// Whether picking up the item (an entity index; -1 for none) is a key beat: a weapon or a
// power-up.
bool isKeyItem(const Session& session, int item);

// The order of the entity's first death in the session, or SIZE_MAX when it never dies.
size_t firstDeathOf(const std::vector<Occurrence>& occurrences, int entity);

// Whether the shooter kills the one shot at within `window` ticks of the shot.
bool killsWith(const std::vector<Occurrence>& occurrences, const Occurrence& shot, int window);

// A run of shots that ends in a told kill (told: occurrences, by order) is told by the shot that
// kills: the firing frames of the same shooter and target in the second before it are left out.
// lead: how long before a kill its shot may be, in ticks.
void dropShotsBeforeKills(const Session& session, const std::vector<Occurrence>& occurrences,
                          const std::set<size_t>& told, int lead,
                          std::vector<FrameDirective>& frames);

// The key beats a level tells: every one at the detailed level; below it, the strongest of
// each of highlightWindows * 2^(level - 1) equal stretches from the first beat to the last.
// A stretch is two of the next level's, so each level tells what the level below tells, and
// the highlights are spread over the whole session.
// occurrences: every event of the session, in log order.
std::set<size_t> beatsForLevel(const Session& session, const scener::ScenedStory& story, int pov,
                               const std::vector<Occurrence>& occurrences, int level,
                               int highlightWindows);

}  // namespace gamecomic::director
