// Narration where the pictures cannot tell (CRAFT.md, "Words"): caption boxes in the narrator's
// voice, made from the log between one frame and the next.
#pragma once

#include <string_view>
#include <vector>

#include "director/directing.h"
#include "director/key_beats.h"
#include "log/replay.h"
#include "log/session.h"

namespace gamecomic::director {

// Over a told script (its ending included): the point of view's kills that no frame shows (no
// shot, fall or kill frame within a second of the kill has the victim in it) are said in a frame's
// narration, one sentence for those it takes: "On the way, Green downs two imps and a zombieman."
// on a scene's opening ("Green has already downed …" on the book's first frame), "Green also downs
// an imp." inside a scene, "Before the end, …" on the ending, whose tally would otherwise count
// kills a reader never saw. Kills wait for the first frame after them with no words or sound effect
// of its own (no shot, no fall) that comes six frames or more after the last narration inside a
// scene; a scene's opening, the ending and the last frame always take them.
void narrateKillsOffThePage(DirectingScript& script, const Session& session,
                            const std::vector<Occurrence>& occurrences, int pov);

// After each death of a player that the book shows (the point of view's by its death frames,
// another's by words saying who killed it: "The imp kills Blue!") and that it comes back from
// (the log spawns it again before it dies again), the first frame after it spawns and before it
// dies again that shows it (not another death's nor the ending) says "Moments later, Green
// respawns." (the "Moments later" within five seconds of the spawn), joining a caption that
// opens it ("Green respawns. Soon after, in …"); where none does, for the point of view, the
// first frame with no words or sound of its own once the fall is over (two seconds on), before
// another death or the ending: "Green respawns."
void narrateComebacks(DirectingScript& script, const Session& session,
                      const std::vector<Occurrence>& occurrences, int pov);

// In reading order, a killer of the point of view that struck before in the book (by the name a
// reader knows it by: two barons of hell are one to the reader) strikes "again", then "yet
// again": "The imp kills Green again!".
void sayWhoStrikesAgain(DirectingScript& script, const Session& session, int pov);

// The last page closes the story: the point of view where it stands when the session ends at
// lastTick (or a second after it fell, where it lies dead), a big panel, and a caption with the
// tally of the session in the narrator's voice ("In all, Green downed 11 foes and fell twice.
// Blue downed 8."; with three players or more, who downed the most) and "THE END". REQUIRES:
// last has a frame.
inline constexpr std::string_view kTheEnd = "THE END";  // the ending caption's last words
void closeTheStory(SceneDirective& last, const Session& session,
                   const std::vector<Occurrence>& occurrences, const Replay& replay, int pov,
                   int lastTick);

// The health from which a monster is one of the strong (a cacodemon and up): the ones a book's
// title names when the cover shows them falling.
inline constexpr int kStrongMonsterHealth = 400;

// The fall of the strongest monster the book shows going down (kStrongMonsterHealth or more:
// what the cover's title names) is said where it happens, so the story pays off what its title
// promised, and who did it: "Green brings down the hell knight!" ("The hell knight falls!" when
// no player did) on that frame, unless it has words of its own.
void narrateTheStrongestFall(DirectingScript& script, const Session& session);

}  // namespace gamecomic::director
