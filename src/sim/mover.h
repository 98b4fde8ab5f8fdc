// Doors and lifts: a door's ceiling rises to let bodies through and comes down again; a lift's
// floor lowers for them and rises again (a pit's floor, which has nothing lower, rises to let
// them out and comes down again). Each waits a while away from rest before it returns.
#pragma once

#include <functional>
#include <glm/vec2.hpp>
#include <vector>

#include "world/world.h"

namespace gamecomic::sim {

struct Game;

inline constexpr int kDoorOpenTics = 150;
inline constexpr int kLiftWaitTics = 105;
inline constexpr double kDoorSpeed = 4;  // units a tic, doors and lifts alike

enum class MoverState {
  kAtRest,      // closed door, raised lift
  kMovingAway,  // opening, lowering
  kAway,        // open, lowered: waiting to return
  kReturning,   // closing, rising
};

// What one tic did to a mover.
enum class MoverStep {
  kMoved,       // it moved or waited
  kReopened,    // a door closing on a body: it opens again, without moving this tic
  kCameToRest,  // it is back at rest
};

struct Mover {  // a door (ceiling) or a lift (floor)
  int sector = -1;
  bool door = true;
  double rest = 0;  // closed ceiling / raised floor
  double away = 0;  // open ceiling / lowered floor
  double current = 0;
  MoverState state = MoverState::kAtRest;
  int awayUntil = 0;
  int by = -1;  // actor that set it going
  glm::dvec2 boundsMin{0, 0}, boundsMax{0, 0};

  int waitTics() const { return door ? kDoorOpenTics : kLiftWaitTics; }
  // Sets it going away from rest; true when it does so now. One already on its way or away
  // stays away longer instead.
  bool start(int tick, int actor);
  // One tic. occupied: whether a body stands in its bounds (asked only when a door needs to
  // know, as a body keeps a door from closing on it).
  MoverStep advance(int tick, const std::function<bool()>& occupied);
};

// The doors and lifts of a map, found from its sectors' motions.
class Movers {
 public:
  Movers() = default;
  Movers(const world::World& world, const world::Spatial& spatial);

  // The mover of a sector, nullptr where the sector is neither door nor lift.
  Mover* ofSector(int sector);
  std::vector<Mover>& all() { return movers_; }

 private:
  std::vector<Mover> movers_;
  std::vector<int> moverOfSector_;
};

// An actor opens a door or calls a lift (on its way through it).
void startMover(Game& game, int sector, int by);
// One tic of every mover: the spatial's heights follow them.
void moveMovers(Game& game);

}  // namespace gamecomic::sim
