// What bots say: lines for the situations of a session, and the replies that make them
// conversations. "{name}" stands for the addressee's name, "{kind}" for a monster's kind.
#pragma once

#include <set>
#include <string>
#include <string_view>

#include "core/random.h"

namespace gamecomic::sim {

enum class Situation {
  kGreeting,     // two players meet (again)
  kWarning,      // a player first sees a monster
  kTaunt,        // after a kill
  kHurt,         // health is low
  kNewWeapon,    // picked up a better weapon
  kPartnerDown,  // a team mate died
  kFragged,      // deathmatch: after killing another player
  kShielded,     // picked up a protecting power-up
  kQuiet,        // nothing has happened for a while
};

// A line for the situation, with {name} and {kind} filled in: one not in said while the
// situation has such a line (people do not say the same words twice in a row of minutes).
// One draw of rng whatever said holds, so the words never change how the game is played.
std::string lineFor(Situation situation, Rng& rng, std::string_view name, std::string_view kind,
                    const std::set<std::string>& said = {});
// A reply to a line said in that situation, likewise; "" when this situation gets no reply.
std::string replyFor(Situation situation, Rng& rng, std::string_view name, std::string_view kind,
                     const std::set<std::string>& said = {});

}  // namespace gamecomic::sim
