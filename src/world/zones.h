// Zones: the rooms of a map, grouped from sectors, and the passages between them with their
// kind (door, stairs, lift, indoor/outdoor, plain opening). The scener's change of location
// (paper §5) is a move from one zone to another; captions name zones ("the courtyard").
//
// Every sector belongs to exactly one zone. Ids are "z0", "z1", ... in order of each zone's
// lowest sector index, so they are stable for a given map; names are unique within the map.
#pragma once

#include <glm/vec2.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "world/map.h"
#include "world/spatial.h"

namespace gamecomic::world {

enum class PassageKind : uint8_t {
  kDoor,     // through a door sector
  kStairs,   // up or down steps
  kLift,     // a lift (platform) carries you
  kOutdoor,  // between indoors and outdoors (a sky ceiling on one side only)
  kOpening,  // a plain opening
};
const char* passageKindName(PassageKind kind);  // "door", "stairs", "lift", "outdoor", "opening"

struct Zone {
  std::string id;    // "z4"
  std::string name;  // "the courtyard", "the dark hall", "the nukage pool"; unique in the map
  std::vector<int> sectors;
  bool outdoor = false;     // most of its floor lies under the sky
  double area = 0;          // floor area, square map units
  glm::dvec2 centre{0, 0};  // area-weighted centre of its sectors' bounding boxes
  glm::dvec2 boundsMin{0, 0};
  glm::dvec2 boundsMax{0, 0};
  int light = 0;           // area-weighted light level
  double floorHeight = 0;  // area-weighted
};

struct Passage {
  int zoneA = 0;  // zone indexes, zoneA < zoneB
  int zoneB = 0;
  PassageKind kind = PassageKind::kOpening;
  std::vector<int> linedefs;       // the two-sided lines walked through
  glm::dvec2 centre{0, 0};         // middle of those lines
  KeyColor key = KeyColor::kNone;  // a locked door's key
};

struct Zones {
  std::vector<Zone> zones;
  std::vector<Passage> passages;  // one per pair of zones (the most telling kind wins)
  std::vector<int> zoneOfSector;

  // The zone with that id, or nullptr.
  const Zone* find(std::string_view id) const;
  // The zone containing a point, kNoIndex outside the map.
  int zoneAt(const Spatial& spatial, glm::dvec2 point) const;
};

Zones buildZones(const Map& map, const std::vector<SectorMotion>& motions);

}  // namespace gamecomic::world
