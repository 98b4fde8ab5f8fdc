// What bots say: lines for the situations of a session, and the replies that make them
// conversations. "{name}" stands for the addressee's name, "{kind}" for a monster's kind.
#pragma once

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

// A line for the situation, with {name} and {kind} filled in.
std::string lineFor(Situation situation, Rng& rng, std::string_view name, std::string_view kind);
// A reply to a line said in that situation; "" when this situation gets no reply.
std::string replyFor(Situation situation, Rng& rng, std::string_view name, std::string_view kind);

}  // namespace gamecomic::sim
