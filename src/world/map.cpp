// Map lumps read record by record, every index checked against the lump it points into.
#include "world/map.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <map>
#include <optional>

#include "core/text.h"

namespace gamecomic::world {

namespace {

constexpr std::array<const char*, 11> kMapLumpNames = {"THINGS", "LINEDEFS", "SIDEDEFS", "VERTEXES",
                                                       "SEGS",   "SSECTORS", "NODES",    "SECTORS",
                                                       "REJECT", "BLOCKMAP", "BEHAVIOR"};

bool isMapLumpName(std::string_view name) {
  for (const char* known : kMapLumpNames)
    if (name == known) return true;
  return false;
}

constexpr uint16_t kNoSide = 0xFFFF;

class MapReader {
 public:
  MapReader(const Wad& wad, std::string mapName, size_t marker)
      : wad_(wad), mapName_(std::move(mapName)) {
    for (size_t i = marker + 1; i < wad.lumpCount() && isMapLumpName(wad.lump(i).name); ++i)
      if (!lumps_.count(wad.lump(i).name)) lumps_[wad.lump(i).name] = i;
  }

  bool has(const std::string& lump) const { return lumps_.count(lump) != 0; }

  // The reader of a required lump whose size must be a whole number of records.
  LumpReader records(const std::string& lump, size_t recordSize, size_t& count) const {
    const auto found = lumps_.find(lump);
    if (found == lumps_.end()) throw wad_.error(lumpName(lump), "the map has no such lump");
    LumpReader reader(wad_, lumpName(lump), wad_.bytes(found->second));
    if (reader.size() % recordSize != 0)
      throw reader.error("its size " + std::to_string(reader.size()) +
                         " is not a whole number of " + std::to_string(recordSize) +
                         "-byte records");
    count = reader.size() / recordSize;
    return reader;
  }

  std::string lumpName(const std::string& lump) const { return lump + " of " + mapName_; }

  InputError error(const std::string& lump, const std::string& message) const {
    return wad_.error(lumpName(lump), message);
  }

 private:
  const Wad& wad_;
  std::string mapName_;
  std::map<std::string, size_t> lumps_;
};

}  // namespace

bool thingAppears(uint16_t flags, int skill, bool multiplayer) {
  if ((flags & kThingMultiplayer) && !multiplayer) return false;
  if (skill <= 2) return flags & kThingEasy;
  if (skill == 3) return flags & kThingMedium;
  return flags & kThingHard;
}

int Map::frontSector(const Linedef& line) const {
  return line.front == kNoIndex ? kNoIndex : sidedefs[line.front].sector;
}

int Map::backSector(const Linedef& line) const {
  return line.back == kNoIndex ? kNoIndex : sidedefs[line.back].sector;
}

std::vector<std::string> mapNames(const Wad& wad) {
  std::vector<std::string> names;
  for (size_t i = 0; i + 1 < wad.lumpCount(); ++i)
    if (wad.lump(i + 1).name == "THINGS" && !isMapLumpName(wad.lump(i).name))
      names.push_back(wad.lump(i).name);
  return names;
}

void requireMap(const Wad& wad, const std::string& mapName, const FileLoc& where) {
  const auto maps = mapNames(wad);
  if (std::find(maps.begin(), maps.end(), mapName) != maps.end()) return;
  throw InputError(
      where, "the map '" + mapName + "' is not in " + wad.label() + didYouMean(mapName, maps) +
                 (maps.empty() ? "; it has no maps" : "; its maps are " + join(maps, ", ")));
}

Map readMap(const Wad& wad, const std::string& mapName) {
  std::optional<size_t> marker;
  for (size_t i = wad.lumpCount(); i-- > 0;) {
    if (wad.lump(i).name == mapName && i + 1 < wad.lumpCount() &&
        isMapLumpName(wad.lump(i + 1).name)) {
      marker = i;
      break;
    }
  }
  if (!marker) {
    const auto names = mapNames(wad);
    if (wad.find(mapName))
      throw wad.error(mapName, "the lump is not followed by map lumps (THINGS, LINEDEFS, ...)");
    throw InputError(FileLoc{wad.label(), 0}, "no map " + mapName + didYouMean(mapName, names) +
                                                  (names.empty() ? " (the WAD has no maps)" : ""));
  }
  MapReader in(wad, mapName, *marker);
  if (in.has("BEHAVIOR")) throw in.error("BEHAVIOR", "Hexen-format maps are not supported");

  Map map;
  map.name = mapName;
  map.wadLabel = wad.label();
  size_t count = 0;

  {
    const auto r = in.records("VERTEXES", 4, count);
    map.vertexes.resize(count);
    for (size_t i = 0; i < count; ++i)
      map.vertexes[i] = {double(r.s16(i * 4)), double(r.s16(i * 4 + 2))};
  }
  {
    const auto r = in.records("SECTORS", 26, count);
    map.sectors.resize(count);
    for (size_t i = 0; i < count; ++i) {
      const size_t at = i * 26;
      Sector& s = map.sectors[i];
      s.floorHeight = r.s16(at);
      s.ceilingHeight = r.s16(at + 2);
      s.floorFlat = r.name8(at + 4);
      s.ceilingFlat = r.name8(at + 12);
      s.light = r.s16(at + 20);
      s.special = r.u16(at + 22);
      s.tag = r.u16(at + 24);
    }
  }
  {
    const auto r = in.records("SIDEDEFS", 30, count);
    map.sidedefs.resize(count);
    for (size_t i = 0; i < count; ++i) {
      const size_t at = i * 30;
      Sidedef& s = map.sidedefs[i];
      s.xOffset = r.s16(at);
      s.yOffset = r.s16(at + 2);
      s.upper = r.name8(at + 4);
      s.lower = r.name8(at + 12);
      s.middle = r.name8(at + 20);
      s.sector = r.u16(at + 28);
      if (static_cast<size_t>(s.sector) >= map.sectors.size())
        throw r.error("sidedef " + std::to_string(i) + " names sector " + std::to_string(s.sector) +
                      " but there are " + std::to_string(map.sectors.size()) + " sectors");
    }
  }
  {
    const auto r = in.records("LINEDEFS", 14, count);
    map.linedefs.resize(count);
    for (size_t i = 0; i < count; ++i) {
      const size_t at = i * 14;
      Linedef& l = map.linedefs[i];
      l.v1 = r.u16(at);
      l.v2 = r.u16(at + 2);
      l.flags = r.u16(at + 4);
      l.special = r.u16(at + 6);
      l.tag = r.u16(at + 8);
      const uint16_t front = r.u16(at + 10), back = r.u16(at + 12);
      const std::string which = "linedef " + std::to_string(i);
      if (static_cast<size_t>(l.v1) >= map.vertexes.size() ||
          static_cast<size_t>(l.v2) >= map.vertexes.size())
        throw r.error(which + " names vertex " + std::to_string(std::max(l.v1, l.v2)) +
                      " but there are " + std::to_string(map.vertexes.size()) + " vertexes");
      if (front == kNoSide) throw r.error(which + " has no front sidedef");
      if (front >= map.sidedefs.size() || (back != kNoSide && back >= map.sidedefs.size()))
        throw r.error(which + " names sidedef " +
                      std::to_string(front >= map.sidedefs.size() ? front : back) +
                      " but there are " + std::to_string(map.sidedefs.size()) + " sidedefs");
      l.front = front;
      l.back = back == kNoSide ? kNoIndex : back;
    }
  }
  {
    const auto r = in.records("THINGS", 10, count);
    map.things.resize(count);
    for (size_t i = 0; i < count; ++i) {
      const size_t at = i * 10;
      Thing& t = map.things[i];
      t.x = r.s16(at);
      t.y = r.s16(at + 2);
      t.angle = r.s16(at + 4);
      t.type = r.u16(at + 6);
      t.flags = r.u16(at + 8);
    }
  }

  // The node builder's output is optional; extended (ZDoom) node formats are skipped.
  const auto standardNodes = [&](const std::string& lump) {
    if (!in.has(lump)) return false;
    size_t n = 0;
    const auto r = in.records(lump, 1, n);
    return n == 0 || n < 4 ||
           (r.name8(0).substr(0, 4) != "ZNOD" && r.name8(0).substr(0, 4) != "XNOD" &&
            r.name8(0).substr(0, 4) != "ZGLN" && r.name8(0).substr(0, 4) != "XGLN");
  };
  if (in.has("SEGS") && in.has("SSECTORS") && in.has("NODES") && standardNodes("SSECTORS") &&
      standardNodes("NODES")) {
    {
      const auto r = in.records("SEGS", 12, count);
      map.segs.resize(count);
      for (size_t i = 0; i < count; ++i) {
        const size_t at = i * 12;
        Seg& s = map.segs[i];
        s.v1 = r.u16(at);
        s.v2 = r.u16(at + 2);
        s.angle = r.u16(at + 4);
        s.linedef = r.u16(at + 6);
        s.side = r.u16(at + 8);
        s.offset = r.s16(at + 10);
        if (static_cast<size_t>(s.v1) >= map.vertexes.size() ||
            static_cast<size_t>(s.v2) >= map.vertexes.size() ||
            static_cast<size_t>(s.linedef) >= map.linedefs.size() || s.side > 1)
          throw r.error("seg " + std::to_string(i) +
                        " names a vertex, linedef or side out of range");
        if (s.side == 1 && map.linedefs[s.linedef].back == kNoIndex)
          throw r.error("seg " + std::to_string(i) + " is on the back of one-sided linedef " +
                        std::to_string(s.linedef));
      }
    }
    {
      const auto r = in.records("SSECTORS", 4, count);
      map.subsectors.resize(count);
      for (size_t i = 0; i < count; ++i) {
        Subsector& s = map.subsectors[i];
        s.segCount = r.u16(i * 4);
        s.firstSeg = r.u16(i * 4 + 2);
        if (static_cast<size_t>(s.firstSeg) + s.segCount > map.segs.size())
          throw r.error("subsector " + std::to_string(i) + " names segs past the " +
                        std::to_string(map.segs.size()) + " of SEGS");
      }
    }
    {
      const auto r = in.records("NODES", 28, count);
      map.nodes.resize(count);
      for (size_t i = 0; i < count; ++i) {
        const size_t at = i * 28;
        Node& n = map.nodes[i];
        n.x = r.s16(at);
        n.y = r.s16(at + 2);
        n.dx = r.s16(at + 4);
        n.dy = r.s16(at + 6);
        for (int k = 0; k < 4; ++k) {
          n.rightBox[k] = r.s16(at + 8 + 2 * k);
          n.leftBox[k] = r.s16(at + 16 + 2 * k);
        }
        n.rightChild = r.u16(at + 24);
        n.leftChild = r.u16(at + 26);
        for (int child : {n.rightChild, n.leftChild}) {
          const bool leaf = child & kSubsectorBit;
          const size_t index = child & ~kSubsectorBit;
          if (leaf ? index >= map.subsectors.size() : index >= i)
            throw r.error("node " + std::to_string(i) + " names " +
                          (leaf ? "subsector " : "node ") + std::to_string(index) +
                          ", out of range");
        }
      }
    }
  }
  return map;
}

}  // namespace gamecomic::world
