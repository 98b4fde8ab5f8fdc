// One Doom-format map read from a WAD: things, lines, sides, vertexes, sectors, and the
// node builder's SEGS/SSECTORS/NODES when present.
//
// Reading is strict: a missing map or map lump, a lump whose size is not a whole number of
// records, and any index out of range (a line's vertex or sidedef, a sidedef's sector, a seg's
// line) is an InputError naming the WAD, the lump and the map. Hexen-format maps are refused.
// Coordinates are Doom map units, x east, y north; heights are z up.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "world/wad.h"

namespace gamecomic::world {

inline constexpr int kNoIndex = -1;

struct Vertex {
  double x = 0;
  double y = 0;
};

struct Thing {
  double x = 0;
  double y = 0;
  int angle = 0;       // degrees, 0 = east, counter-clockwise
  int type = 0;        // doomednum; see things.h
  uint16_t flags = 0;  // kThingEasy... below
};

// Thing flags (Doom): which skills a thing appears at, deaf monsters, multiplayer only.
inline constexpr uint16_t kThingEasy = 0x0001;         // skills 1 and 2
inline constexpr uint16_t kThingMedium = 0x0002;       // skill 3
inline constexpr uint16_t kThingHard = 0x0004;         // skills 4 and 5
inline constexpr uint16_t kThingAmbush = 0x0008;       // deaf: waits until it sees a player
inline constexpr uint16_t kThingMultiplayer = 0x0010;  // not in single player
// True when a thing with these flags is placed at skill 1..5 in that mode.
bool thingAppears(uint16_t flags, int skill, bool multiplayer);

struct Linedef {
  int v1 = 0;  // vertex indexes; the front side is on the right going v1 -> v2
  int v2 = 0;
  uint16_t flags = 0;    // kLineBlocking...
  int special = 0;       // action number (doors, lifts, exits...)
  int tag = 0;           // sectors with this tag are acted on
  int front = kNoIndex;  // sidedef indexes; front is always present on a valid map
  int back = kNoIndex;   // kNoIndex on one-sided lines
};

inline constexpr uint16_t kLineBlocking = 0x0001;  // blocks players and monsters
inline constexpr uint16_t kLineBlockMonsters = 0x0002;
inline constexpr uint16_t kLineTwoSided = 0x0004;
inline constexpr uint16_t kLineUpperUnpegged = 0x0008;
inline constexpr uint16_t kLineLowerUnpegged = 0x0010;
inline constexpr uint16_t kLineSecret = 0x0020;
inline constexpr uint16_t kLineBlockSound = 0x0040;
inline constexpr uint16_t kLineNeverOnMap = 0x0080;
inline constexpr uint16_t kLineAlwaysOnMap = 0x0100;

struct Sidedef {
  int xOffset = 0;
  int yOffset = 0;
  std::string upper;  // texture names; "-" for none
  std::string lower;
  std::string middle;
  int sector = 0;
};

struct Sector {
  int floorHeight = 0;
  int ceilingHeight = 0;
  std::string floorFlat;
  std::string ceilingFlat;  // "F_SKY1" is the sky
  int light = 160;          // 0..255
  int special = 0;
  int tag = 0;

  bool skyCeiling() const { return ceilingFlat == "F_SKY1"; }
};

struct Seg {
  int v1 = 0;
  int v2 = 0;
  int angle = 0;  // binary angle (0..65535)
  int linedef = 0;
  int side = 0;  // 0 front, 1 back
  int offset = 0;
};

struct Subsector {
  int segCount = 0;
  int firstSeg = 0;
};

struct Node {
  double x = 0, y = 0, dx = 0, dy = 0;  // partition line
  double rightBox[4] = {0, 0, 0, 0};    // top, bottom, left, right
  double leftBox[4] = {0, 0, 0, 0};
  int rightChild = 0;  // with kSubsectorBit set: a subsector index
  int leftChild = 0;
};
inline constexpr int kSubsectorBit = 0x8000;

struct Map {
  std::string name;      // "E1M1", "MAP01"
  std::string wadLabel;  // the WAD it came from, for messages
  std::vector<Thing> things;
  std::vector<Linedef> linedefs;
  std::vector<Sidedef> sidedefs;
  std::vector<Vertex> vertexes;
  std::vector<Sector> sectors;
  std::vector<Seg> segs;  // empty when the WAD has no nodes
  std::vector<Subsector> subsectors;
  std::vector<Node> nodes;

  // The sector on the front / back of a line, kNoIndex where there is no such side.
  int frontSector(const Linedef& line) const;
  int backSector(const Linedef& line) const;
};

// The maps in a WAD, in directory order ("E1M1", ..., "MAP01", ...).
std::vector<std::string> mapNames(const Wad& wad);

// Throws InputError at `where` (the log's or scenario's line that names the map) when the WAD
// has no map of that name, with a close name and the maps it has.
void requireMap(const Wad& wad, const std::string& mapName, const FileLoc& where);

// Reads one map. An unknown map name is an InputError listing a close name (did you mean).
Map readMap(const Wad& wad, const std::string& mapName);

}  // namespace gamecomic::world
