// Fights told action to action (paper §3 and §6): once a scene's idioms have told it, each run of
// the point of view's kills is retold in as few frames as tell it. Every kill is its shot (the
// killer firing at the victim still standing, the tick before it falls at the latest) and its
// fall; shots that come close together are one frame with every target in it, and so are falls.
// The other action of the fight (hits that kill nobody, wide shots, arrivals, small pickups) is
// left out, and a line said in the fight becomes a balloon on one of its frames (talk over
// action).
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
  std::string weapon;  // the killer's, for the shot's sound; may be empty
};

struct FightRules {
  int runGap = 70;    // ticks between kills of one run
  int reach = 35;     // ticks around a run's kills that are its fight
  int mergeGap = 17;  // ticks between shots, or falls, told by one frame
  int fallDelay = 6;  // ticks from a kill to its fall's frame: hit, going down, still a figure
                      // (twice as long for a strong monster, whose first frames of dying still
                      // stand upright)
  size_t victimsPerFrame = 3;  // most victims one fall frame shows
};

// frames: one scene's, in time order (kept so). kills: the kills it tells, any order. A line
// goes over the nearest frame whose subject is its speaker; otherwise it keeps its own frame.
void tellFightsActionToAction(std::vector<FrameDirective>& frames, std::vector<ToldKill> kills,
                              const Session& session, const FightRules& rules);

// A line another player says in the two seconds after a kill of its own is about it ("Down you
// go, imp!"); its kill is no beat of the point of view's, so nothing else shows it. The line is
// said over that kill's shot instead, the speaker firing at the victim still standing, and the
// victim's fall follows (as a fight's would, with its cry), so that the kill it claims is seen.
// Lines of several frames, lines over a fight's frames, warnings, lines said after a player fell
// since the kill (they answer that death) and kills a frame of the scene shows already stay as
// they are. frames: one scene's (kept in time order), from sceneStart on.
struct Occurrence;
void sayOverOwnShots(std::vector<FrameDirective>& frames, const Session& session,
                     const std::vector<Occurrence>& occurrences, int pov, int sceneStart,
                     const FightRules& rules);

// How far a frame at frameTick is from a line said at lineTick, for the line to go over it: a
// frame before the line counts three times, since it shows the words before what they answer
// ("That's one less imp!" over the shot, before the imp falls).
inline int talkDistance(int frameTick, int lineTick) {
  return frameTick >= lineTick ? frameTick - lineTick : 3 * (lineTick - frameTick);
}

}  // namespace gamecomic::director
