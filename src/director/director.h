// The director (paper §6): a scened story at a level of detail becomes a directing script,
// every interesting scene opened by an exposition frame and every interesting event told by
// idioms (idioms.h). Cameras are chosen afterwards by the camera solver (camera_solver.h).
//
//   DirectingScript script = directStory(story, session, {.level = 2});
//   solveCameras(script, solver);
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "director/directing.h"
#include "director/fights.h"
#include "director/idioms.h"
#include "log/session.h"
#include "scener/scened.h"

namespace gamecomic::director {

struct DirectorConfig {
  int level = 2;                    // level of detail 1..4, used when threshold is unset
  std::optional<double> threshold;  // an explicit threshold on the smoothed l
  std::vector<Idiom> idioms = defaultIdioms();
  int idiomsPerEvent = 3;          // at most this many idioms tell one interesting event
  int firstPersonGap = 350;        // ticks between first-person looks at one shield
  int manyEntities = 3;            // others in an event that make it a melee (one wide frame)
  double participantShare = 0.15;  // of the largest participant's weight, to count as one
  size_t balloonCharacters = 90;   // longer text goes on in the next, equivalent frame
  int conversationGap = 105;       // ticks: lines this close belong to one conversation
  int eventLead = 35;              // ticks before an interesting event where its cause is sought
                                   // (the smoothed l rises after the shot that raises it)
  int expositionLead = 10;         // ticks between a scene's opening frame and its first event
  int stillGap = 1050;             // ticks: a scene this soon after one in the same zone is "still"
                                   // there; later, or elsewhere, it comes "later"
  int laterGap = 350;              // ticks between frames of a scene, the point of view elsewhere,
                                   // that make the later one say where it is
  int beatSceneReach = 350;        // ticks around key beats outside every scene of the story:
                                   // a scene of its own, which takes in beats this close
  int talkOverActionGap = 35;      // ticks: a line this near a fight's frame is said on it
  FightRules fights;               // how a run of kills is told (fights.h)
  int highlightWindows = 6;        // level 1 tells the strongest key beat of each of this many
                                   // stretches of the session; each finer level twice as many
  // Bounds on what a level tells, whatever the session holds (index: level - 1): the frames of
  // the whole book (what the coarser levels tell comes first, so it is kept), and the lines of
  // one conversation told around the line that starts it (the others start their own).
  std::array<size_t, 4> maxFrames{60, 160, 400, 1200};
  std::array<size_t, 4> conversationLines{4, 6, 10, 16};
  std::string levelName;   // the map's name in its WAD (world/level_names.h), which the book's
                           // first caption opens with; empty: none
  std::string scenedPath;  // written into the script
  std::string logPath;     // written into the script
};

// Throws InputError (at the story) when the story's point of view is not an entity of the
// session. REQUIRES: session is the log the story was made from. Throws UsageError for a level
// outside 1..4.
DirectingScript directStory(const scener::ScenedStory& story, const Session& session,
                            const DirectorConfig& config);

// Text cut into pieces of at most `limit` characters on word boundaries (a longer word is a piece
// of its own); every word kept, in order.
std::vector<std::string> splitBalloonText(const std::string& text, size_t limit);

}  // namespace gamecomic::director
