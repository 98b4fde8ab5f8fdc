// The interaction script: the iHoods of all entities over the whole session (paper §5, §9).
//
// An entity's iHood over time is a list of intervals, one per interaction R(t, f, e, e') that
// holds for a stretch of ticks: an event kind between its on and off (durative) or for its
// active duration after its outset (action), or proximity (e' inside the vicinity sphere of
// e; a corpse, an entity whose hit points ran out, is near no one). It is computed once per
// log and profile, cached, and shared by every point of view: weights and importances are
// applied later, so a new point of view or granularity costs only a pass over one entity's
// intervals.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "log/session.h"
#include "scener/profile.h"

namespace gamecomic::scener {

// Version of the script's contents and of its cache file; part of every cache key.
inline constexpr uint32_t kInteractionScriptVersion = 2;
// Index of the proximity kind in InteractionScript::kinds.
inline constexpr int kProximityKind = 0;

struct Interaction {
  int32_t start = 0;   // first tick it holds
  int32_t end = 0;     // first tick it no longer holds; end > start
  int32_t other = -1;  // the other entity, -1 for an action of the entity alone
  uint16_t kind = 0;   // index into InteractionScript::kinds
  uint8_t target = 0;  // 1 when the other entity did it to this one (the event's b side)
  uint8_t unused = 0;

  bool operator==(const Interaction&) const = default;
};

// An enter event: the entity went into another zone through a passage.
struct LocationChange {
  int32_t tick = 0;
  int32_t zone = -1;     // index into Session::zones
  int32_t from = -1;     // -1 when unknown
  int32_t passage = -1;  // index into InteractionScript::passages, -1 when none was given

  bool operator==(const LocationChange&) const = default;
};

// A word of the log (event kind or passage) and the line of its first use.
struct FirstUse {
  std::string name;
  int line = 0;

  bool operator==(const FirstUse&) const = default;
};

struct InteractionScript {
  uint64_t key = 0;  // scriptKey() of the log and profile it was made from
  int lastTick = 0;
  int entityCount = 0;
  std::vector<std::string> kinds;      // kinds[kProximityKind] == "near", then the profile's
  std::vector<FirstUse> passages;      // every via word of the log's enter events
  std::vector<FirstUse> unnamedKinds;  // event kinds the profile does not name (weight 0)
  // The intervals of entity e are interactions[interactionStart[e] .. interactionStart[e+1]),
  // sorted by start, then kind, then other.
  std::vector<Interaction> interactions;
  std::vector<uint32_t> interactionStart;  // entityCount + 1 offsets
  std::vector<LocationChange> moves;       // by entity, in tick order, like interactions
  std::vector<uint32_t> moveStart;         // entityCount + 1 offsets

  std::span<const Interaction> iHood(int entity) const {
    return {interactions.data() + interactionStart[entity],
            interactions.data() + interactionStart[entity + 1]};
  }
  std::span<const LocationChange> movesOf(int entity) const {
    return {moves.data() + moveStart[entity], moves.data() + moveStart[entity + 1]};
  }
  bool operator==(const InteractionScript&) const = default;
};

// The cache key: the log's content and the parts of the profile the script depends on (the
// radius and the named kinds with their durations), and kInteractionScriptVersion. logHash:
// ContentHash of the log's bytes (computed once: it is also written into the scened log).
uint64_t scriptKey(uint64_t logHash, const Profile& profile);

// REQUIRES: session was read from the bytes that key was computed from.
InteractionScript buildInteractionScript(const Session& session, const Profile& profile,
                                         uint64_t key);

}  // namespace gamecomic::scener
