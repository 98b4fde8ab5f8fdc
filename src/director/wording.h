// The words of frames: names of entities and zones as captions and descriptions say them, and
// the kind of balloon a line is said in.
#pragma once

#include <string>
#include <vector>

#include "core/text.h"  // capitalized
#include "director/directing.h"
#include "log/replay.h"
#include "log/session.h"

namespace gamecomic::director {

// "Green", "the imp" (a monster or item by kind), the id when there is nothing better; "" for -1.
std::string entityName(const Session& session, int entity);
// "Blue, two zombiemen and the imp": names in order, the same kind counted once; with
// indefinite, a single monster or item is "an imp", "a zombieman".
std::string entityNames(const Session& session, const std::vector<int>& entities,
                        bool indefinite = false);
// "a zombieman", "an imp".
std::string withIndefiniteArticle(const std::string& name);
// The zone's readable name as a narrator says it, "" when the log has no such zone: without the
// number that tells apart places of one name on the map ("the north slime pit 5" is "the north
// slime pit"), which reads as a map's label.
std::string zoneName(const Session& session, const std::string& zoneId);
// The name without such a number: "the north slime pit 5" → "the north slime pit".
std::string placeName(const std::string& name);

// "The imp kills Green!"
std::string killsWords(const Session& session, int killer, int victim);

// The living monster a warning warns of: a short line ("Heavy weapon dude ahead!", "Contact!
// There's a cacodemon!") that names a kind (the longest name it holds as words), the nearest of
// that kind to the speaker within 1536 map units at the line's tick; -1 when the line is none.
int warnedOf(const Session& session, const Replay& replay, const Event& say, int tick);

// A count in words up to six ("one", "two" … "six"), in digits beyond.
std::string countWord(size_t count);
void replaceAll(std::string& text, const std::string& from, const std::string& to);

// Shout for "!", whisper for "...", speech otherwise, unless the event says its tone.
BalloonKind balloonKindOf(const Event& event);

}  // namespace gamecomic::director
