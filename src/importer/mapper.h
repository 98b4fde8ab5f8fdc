// The trace mapper: the engine's trace, record by record, into a session log. It keeps only
// what the log needs now (the things alive, the players, the doors that are open), so memory
// does not grow with the length of the demo beyond the log itself.
#pragma once

#include <array>
#include <deque>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "importer/demo.h"
#include "importer/importer.h"
#include "importer/trace.h"
#include "sim/logger.h"
#include "world/world.h"

namespace gamecomic::importer {

class TraceMapper {
 public:
  // result.session must hold the world and zones already.
  TraceMapper(const Demo& demo, const world::World& world, ImportResult& result);

  // Takes the next record; false once the session is complete and no more are wanted.
  bool take(TraceRecord record);
  // Whether the trace said how the session ended (its E record and the counts after it).
  bool complete() const { return complete_; }
  int tic() const { return tic_; }
  // The entities whose death counts toward the level's kills (Doom's MF_COUNTKILL).
  const std::vector<int>& countedKills() const { return countedKills_; }
  // Ends the log; REQUIRES complete().
  void finish();

 private:
  enum class Role { kNone, kPlayerBody, kMonster, kItem, kProjectile };
  struct Thing {
    Role role = Role::kNone;
    std::string kind;
    bool countKill = false;
    int doomednum = -1;
    int entity = -1;  // the session's entity it is, -1 when the log leaves it out
    int player = -1;  // 0..3 while it is a player's body
    bool seen = false;
    EntityState state;
  };
  struct Player {
    int entity = -1;
    int64_t thing = 0;
    int weapon = 1;
  };
  struct ZoneTrack {
    int candidate = -1;
    int tics = 0;
    int teleported = -1;  // the tic of its last jump (a teleporter), -1 for none
  };
  struct Activation {
    int tic = 0;
    int entity = -1;
    int line = 0;
  };
  struct PendingShot {
    int tic = -1;
    size_t event = 0;
  };

  void applyTic();
  void registerThing(const TraceRecord& record);
  void moveThing(const TraceRecord& record);
  void updatePlayer(const TraceRecord& record);
  void moveSector(const TraceRecord& record);
  void applyEvent(const TraceRecord& record, size_t index);
  void trackZones();
  // The players' sight, as simulate logs it: see on/off for who is in a player's view.
  void trackSight();
  void unsee(int entity);
  int entityOf(int64_t thing) const;
  int addEntity(Thing& thing);
  Event& emit(const std::string& kind, int a, int b = -1);
  std::string weaponOf(int64_t inflictor, int64_t source) const;
  std::string nameOf(int entity) const;
  void beat(int entity, const std::string& kind, int with, const std::string& detail);

  const Demo& demo_;
  const world::World& world_;
  ImportResult& result_;
  Session& session_;
  sim::Logger logger_;
  int tic_ = -1;
  bool levelSeen_ = false;
  bool complete_ = false;
  int countsLeft_ = 0;
  std::vector<TraceRecord> pending_;  // the records of the tic being read
  std::map<int64_t, Thing> things_;   // by the trace's id: entities made in its order
  std::array<Player, kMaxPlayers> players_;
  std::vector<EntityState> states_;  // per entity: its state now
  std::vector<bool> touched_;        // per entity: changed this tic
  std::vector<ZoneTrack> zoneTracks_;
  std::vector<int> countedKills_;  // entities whose death the engine counts
  std::map<std::tuple<int, int, int>, std::deque<int>> mapThings_;  // (type, x, y) -> index
  int nextSerial_ = 0;
  int nextProjectile_ = 1;
  size_t eventsThisTic_ = 0;
  std::array<PendingShot, kMaxPlayers> pendingShots_;
  std::deque<Activation> activations_;
  std::unordered_map<int, int> openMovers_;  // sector -> the entity that set it moving
  std::unordered_map<int64_t, std::string> weaponOnTarget_;  // this tic's damage, for kills
  world::Spatial sight_;  // the map as it stands now (doors open), for lines of sight
  std::map<int, std::set<int>> seeing_;  // per player entity: whom it sees
};

}  // namespace gamecomic::importer
