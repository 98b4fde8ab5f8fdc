// Narration where the pictures cannot tell (CRAFT.md, "Words"): caption boxes in the narrator's
// voice, made from the log between one frame and the next.
#pragma once

#include <vector>

#include "director/directing.h"
#include "director/key_beats.h"
#include "log/session.h"

namespace gamecomic::director {

// Over a told script (its ending included): the point of view's kills that no frame shows (no
// frame within a second of the kill has the victim in it) are said on the first frame after
// them, one sentence for those the same frame takes: "On the way, Green downs two imps and a
// zombieman." on a scene's opening ("Green has already downed …" on the book's first), "Green
// also downs an imp." inside a scene, "Before the end, …" on the ending, whose tally would
// otherwise count kills a reader never saw. The sentence goes after the frame's caption, or on the
// first frame after it that has no words of its own when the frame speaks; kills after the last
// frame go to the last.
void narrateKillsOffThePage(DirectingScript& script, const Session& session,
                            const std::vector<Occurrence>& occurrences, int pov);

}  // namespace gamecomic::director
