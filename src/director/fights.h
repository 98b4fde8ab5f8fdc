// Fights told action to action (paper §3 and §6): once a scene's idioms have told it, each run of
// the point of view's kills is retold in as few frames as tell it. The first kill keeps its shot
// and its fall; every later kill of the run only its fall, and falls that come close together are
// one frame with every victim in it. The other action of the fight (hits that kill nobody, wide
// shots, arrivals, small pickups) is left out, and a line said in the fight becomes a balloon on
// one of its frames (talk over action).
#pragma once

#include <string>
#include <vector>

#include "director/directing.h"
#include "log/session.h"

namespace gamecomic::director {

// A kill of the point of view that the scene tells, by entity ids.
struct ToldKill {
  int tick = 0;
  std::string killer;
  std::string victim;
};

struct FightRules {
  int runGap = 70;             // ticks between kills of one run
  int reach = 35;              // ticks around a run's kills that are its fight
  int mergeGap = 17;           // ticks between falls told by one frame
  size_t victimsPerFrame = 3;  // most victims one fall frame shows
};

// frames: one scene's, in time order (kept so). kills: the kills it tells, any order. A line
// goes over the nearest frame whose subject is its speaker; otherwise it keeps its own frame.
void tellFightsActionToAction(std::vector<FrameDirective>& frames, std::vector<ToldKill> kills,
                              const Session& session, const FightRules& rules);

}  // namespace gamecomic::director
