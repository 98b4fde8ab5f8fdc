// Spatial queries over a map for the simulator and the camera solver: the sector at a point,
// floor and ceiling heights, line of sight, movement against walls and steps, which sectors
// are doors and lifts, and a navigation graph over the walkable floor.
//
// A Spatial keeps its own copy of the lines and of each sector's heights, so it stays valid
// when the Map moves; doors and lifts move by setHeights. Queries are exact on the map's
// lines (no BLOCKMAP lump is needed: a grid of 128-unit cells is built from the lines).
#pragma once

#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

#include "world/map.h"
#include "world/things.h"

namespace gamecomic::world {

// Doom's movement rules.
inline constexpr double kMaxStep = 24;  // highest step a walker climbs
inline constexpr double kPlayerRadius = 16;
inline constexpr double kPlayerHeight = 56;
inline constexpr double kPlayerEyeHeight = 41;

struct SectorHeights {
  double floor = 0;
  double ceiling = 0;
};

// How a sector moves, from the line specials that act on it.
struct SectorMotion {
  bool door = false;  // a door: opens up to openCeiling
  // A moving floor: a lift (platform), or a floor a line lowers (to lowFloor) or raises (to
  // highFloor).
  bool lift = false;
  KeyColor key = KeyColor::kNone;  // a locked door's key
  double openCeiling = 0;          // doors: lowest neighbouring ceiling - 4 (Doom's rule)
  double lowFloor = 0;             // lowest neighbouring floor (or its own, if lower)
  double highFloor = 0;            // next higher neighbouring floor (or its own, if none)

  // Where a moving floor at `floor` goes when it moves: down to lowFloor, or where nothing is
  // lower (a pit whose switch raises it), up to highFloor.
  double liftFloor(double floor) const { return lowFloor < floor ? lowFloor : highFloor; }
};
std::vector<SectorMotion> sectorMotions(const Map& map);

// What moves: a circle of radius on the floor, height tall.
struct Body {
  double radius = kPlayerRadius;
  double height = kPlayerHeight;
  double maxStep = kMaxStep;
  bool monster = false;  // monsters are also stopped by kLineBlockMonsters
};

struct MoveResult {
  glm::dvec3 position{0, 0, 0};  // where the body ends, z = the floor under it
  bool blocked = false;          // the whole move was not possible (it may have slid)
  int blockingLine = kNoIndex;   // the first line that stopped it
};

class Spatial {
 public:
  Spatial() = default;
  explicit Spatial(const Map& map);

  // The sector containing the point, kNoIndex outside every sector.
  int sectorAt(glm::dvec2 point) const;
  const SectorHeights& heights(int sector) const { return heights_[sector]; }
  void setHeights(int sector, SectorHeights heights) { heights_[sector] = heights; }
  size_t sectorCount() const { return heights_.size(); }
  // Floor / ceiling at a point; nullopt outside the map.
  std::optional<double> floorAt(glm::dvec2 point) const;
  std::optional<double> ceilingAt(glm::dvec2 point) const;

  // True when the segment between two 3D points crosses no one-sided line and passes every
  // two-sided line inside its opening (above the higher floor, below the lower ceiling).
  // Both points should lie inside the map between their sector's floor and ceiling.
  bool lineOfSight(glm::dvec3 from, glm::dvec3 to) const;

  // True when a body standing at feet position fits there: inside the map, no blocking line
  // within its radius, the floor under it reachable (step <= maxStep from feet.z) and room
  // for its height under every ceiling it overlaps.
  bool fits(glm::dvec3 feet, const Body& body) const;
  // Moves a body by delta on the floor, in steps no longer than its radius; when a step is
  // blocked it slides along the x or y axis, as Doom does. z follows the floor (down any
  // height, up at most maxStep).
  MoveResult move(glm::dvec3 feet, glm::dvec2 delta, const Body& body) const;

  // The highest floor and lowest ceiling under a circle (the sectors it overlaps).
  SectorHeights spanUnder(glm::dvec2 centre, double radius) const;

  // What a body's circle at centre meets, whatever its z: blocked by a wall within its
  // radius (or outside the map), else the span of floor and ceiling under it.
  struct Clearance {
    bool blocked = true;
    int sector = kNoIndex;  // the sector at the centre
    SectorHeights span;
  };
  Clearance clearance(glm::dvec2 centre, const Body& body) const;

  // The lines a segment on the floor crosses, in order from `from` (walk-over triggers,
  // passages). fromFront: the segment goes from the line's front side to its back.
  struct Crossing {
    int linedef = kNoIndex;
    double t = 0;  // 0 at from, 1 at to
    bool fromFront = true;
  };
  std::vector<Crossing> crossings(glm::dvec2 from, glm::dvec2 to) const;

  // Queries are const and keep no state: one Spatial may serve several threads at once.

 private:
  struct Line {
    glm::dvec2 a, b;
    int front = kNoIndex, back = kNoIndex;  // sectors
    uint16_t flags = 0;
    int cellX0 = 0, cellY0 = 0;  // the first grid cell its bounding box touches
  };
  template <typename Visit>
  void forLinesNear(glm::dvec2 lo, glm::dvec2 hi, Visit&& visit) const;
  template <typename Visit>
  void forLinesAlong(glm::dvec2 from, glm::dvec2 to, Visit&& visit) const;
  // The line that stops a body at feet, kNoIndex if none; -2 outside the map or no room.
  int blocker(glm::dvec3 feet, const Body& body, double* floorOut) const;

  std::vector<Line> lines_;
  std::vector<SectorHeights> heights_;
  glm::dvec2 origin_{0, 0};
  int columns_ = 0, rows_ = 0;
  std::vector<std::vector<int>> cells_;  // line indexes per 128-unit cell
};

// A navigation graph: points on the walkable floor about `spacing` apart where a player fits
// (plus one on each player start, pick-up and teleport destination), linked to their
// neighbours when a player can walk between them (the body's z is the highest floor under its
// circle, as in Doom). Doors count as open (a link through a door sector says so); moving
// floors (lifts, floors lowered or raised by a line) give kLift links where riding them
// joins two floors; teleporter lines link the points in front of them to their destination.
// Not modelled: stairs that switches build, crushers, and the order keys must be found in.
enum class NavLink : uint8_t {
  kWalk,      // level or a climbable step
  kDrop,      // down more than a step: one way
  kDoor,      // through a door sector: open it (key if locked)
  kLift,      // onto or off a moving floor: ride it (or trigger it)
  kTeleport,  // walk over a teleporter line from its front: arrive at the destination
};

struct NavNode {
  glm::dvec3 position{0, 0, 0};  // on the floor
  int sector = kNoIndex;
};

struct NavEdge {
  int to = 0;
  NavLink link = NavLink::kWalk;
  float length = 0;
  int sector = kNoIndex;  // the door or moving-floor sector for kDoor / kLift
  KeyColor key = KeyColor::kNone;
  int linedef = kNoIndex;  // the teleporter line for kTeleport
};

struct NavGraph {
  std::vector<NavNode> nodes;
  std::vector<uint32_t> firstEdge;  // edges of node i: edges[firstEdge[i] .. firstEdge[i+1])
  std::vector<NavEdge> edges;
  double spacing = 32;
  // The grid the nodes were laid on: node index per grid point, kNoIndex where none.
  glm::dvec2 origin{0, 0};
  int columns = 0;
  int rows = 0;
  std::vector<int> nodeAtGridPoint;
  std::vector<int> thingNodes;  // nodes placed on player starts and pick-ups, off the grid

  // The node closest to a point that a walker there can reach in a straight line; kNoIndex
  // when there is none within 2 * spacing.
  int nearestNode(const Spatial& spatial, glm::dvec3 feet) const;
  // The shortest path of node indexes from one node to another (A*), empty when unreachable.
  std::vector<int> path(int from, int to) const;
  // How many nodes a walker from `from` can reach (itself included), counting up to limit.
  int reachableCount(int from, int limit) const;
};

NavGraph buildNavGraph(const Map& map, const std::vector<SectorMotion>& motions,
                       double spacing = 32, const Body& body = {});

}  // namespace gamecomic::world
