// Test helpers: WAD bytes written by hand (lumps and a small synthetic map), so corrupt and
// tiny inputs can be made in the test itself.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace gamecomic::world::testing {

class Bytes {
 public:
  Bytes& u8(int v) {
    data.push_back(static_cast<uint8_t>(v));
    return *this;
  }
  Bytes& s16(int v) {
    u8(v & 0xff);
    return u8((v >> 8) & 0xff);
  }
  Bytes& u32(uint32_t v) {
    s16(v & 0xffff);
    return s16(v >> 16);
  }
  Bytes& name(const std::string& n) {
    for (size_t i = 0; i < 8; ++i) u8(i < n.size() ? n[i] : 0);
    return *this;
  }
  std::vector<uint8_t> data;
};

struct LumpBytes {
  std::string name;
  std::vector<uint8_t> data;
};

// A PWAD with these lumps in order: header, lump data, directory at the end.
inline std::vector<uint8_t> makeWad(const std::vector<LumpBytes>& lumps,
                                    const char* magic = "PWAD") {
  Bytes body;
  std::vector<std::pair<uint32_t, uint32_t>> places;
  for (const auto& lump : lumps) {
    places.push_back(
        {static_cast<uint32_t>(12 + body.data.size()), static_cast<uint32_t>(lump.data.size())});
    body.data.insert(body.data.end(), lump.data.begin(), lump.data.end());
  }
  Bytes out;
  for (int i = 0; i < 4; ++i) out.u8(magic[i]);
  out.u32(static_cast<uint32_t>(lumps.size())).u32(static_cast<uint32_t>(12 + body.data.size()));
  out.data.insert(out.data.end(), body.data.begin(), body.data.end());
  for (size_t i = 0; i < lumps.size(); ++i)
    out.u32(places[i].first).u32(places[i].second).name(lumps[i].name);
  return out.data;
}

// A small map: sector 0 is a 512x512 room (floor 0, ceiling 128, light 160) with walls on
// every side; sector 1 a 128x128 pillar-box in its middle raised to floor 64 (a two-sided
// square, too high to step onto). A player start stands at (100, 100) facing east.
struct SyntheticMap {
  std::vector<std::pair<int, int>> vertexes = {{0, 0},     {512, 0},   {512, 512}, {0, 512},
                                               {192, 192}, {320, 192}, {320, 320}, {192, 320}};
  struct Line {
    int v1, v2, flags, special, tag, front, back;
  };
  // Outer walls clockwise so the room is on their right; the box's lines have the room in front.
  std::vector<Line> lines = {{0, 3, 1, 0, 0, 0, -1}, {3, 2, 1, 0, 0, 1, -1}, {2, 1, 1, 0, 0, 2, -1},
                             {1, 0, 1, 0, 0, 3, -1}, {4, 5, 4, 0, 0, 4, 5},  {5, 6, 4, 0, 0, 6, 7},
                             {6, 7, 4, 0, 0, 8, 9},  {7, 4, 4, 0, 0, 10, 11}};
  struct Side {
    int sector;
    std::string upper, lower, middle;
  };
  std::vector<Side> sides = {{0, "-", "-", "WALL"}, {0, "-", "-", "WALL"}, {0, "-", "-", "WALL"},
                             {0, "-", "-", "WALL"}, {0, "-", "WALL", "-"}, {1, "-", "-", "-"},
                             {0, "-", "WALL", "-"}, {1, "-", "-", "-"},    {0, "-", "WALL", "-"},
                             {1, "-", "-", "-"},    {0, "-", "WALL", "-"}, {1, "-", "-", "-"}};
  struct SectorRow {
    int floor, ceiling;
    std::string floorFlat, ceilingFlat;
    int light, special, tag;
  };
  std::vector<SectorRow> sectors = {{0, 128, "FLOOR", "CEIL", 160, 0, 0},
                                    {64, 128, "FLOOR", "CEIL", 200, 0, 0}};
  std::vector<std::vector<int>> things = {{100, 100, 0, 1, 7}};

  std::vector<LumpBytes> lumps(const std::string& mapName = "MAP01") const {
    Bytes t, l, s, v, sec;
    for (const auto& th : things) t.s16(th[0]).s16(th[1]).s16(th[2]).s16(th[3]).s16(th[4]);
    for (const auto& li : lines)
      l.s16(li.v1)
          .s16(li.v2)
          .s16(li.flags)
          .s16(li.special)
          .s16(li.tag)
          .s16(li.front)
          .s16(li.back < 0 ? 0xFFFF : li.back);
    for (const auto& si : sides)
      s.s16(0).s16(0).name(si.upper).name(si.lower).name(si.middle).s16(si.sector);
    for (const auto& ve : vertexes) v.s16(ve.first).s16(ve.second);
    for (const auto& se : sectors)
      sec.s16(se.floor)
          .s16(se.ceiling)
          .name(se.floorFlat)
          .name(se.ceilingFlat)
          .s16(se.light)
          .s16(se.special)
          .s16(se.tag);
    return {{mapName, {}},        {"THINGS", t.data},   {"LINEDEFS", l.data},
            {"SIDEDEFS", s.data}, {"VERTEXES", v.data}, {"SECTORS", sec.data}};
  }
};

// A 64x128 wall patch: one post a column.
inline std::vector<uint8_t> wallPatch() {
  Bytes patch;
  patch.s16(64).s16(128).s16(0).s16(0);
  const uint32_t columnBytes = 4 + 128 + 1;
  for (uint32_t x = 0; x < 64; ++x) patch.u32(8 + 64 * 4 + x * columnBytes);
  for (int x = 0; x < 64; ++x) {
    patch.u8(0).u8(128).u8(0);
    for (int y = 0; y < 128; ++y) patch.u8(160 + ((x / 16 + y / 16) % 2) * 16);
    patch.u8(0).u8(0xff);
  }
  return patch.data;
}

// What a map needs around it to be drawn: a palette, the 32 light maps of
// COLORMAP (not the last two), the WALL texture and the FLOOR and CEIL flats.
inline std::vector<LumpBytes> drawableLumps() {
  Bytes pnames, texture1;
  pnames.u32(1).name("WALLP");
  texture1.u32(1).u32(8).name("WALL").u32(0).s16(64).s16(128).u32(0).s16(1);
  texture1.s16(0).s16(0).s16(0).s16(1).s16(0);
  std::vector<uint8_t> palette, colormap, flat(4096);
  for (int i = 0; i < 256; ++i) palette.insert(palette.end(), 3, static_cast<uint8_t>(i));
  for (int light = 0; light < 32; ++light) {
    for (int i = 0; i < 256; ++i) colormap.push_back(static_cast<uint8_t>(i * (32 - light) / 32));
  }
  for (size_t i = 0; i < flat.size(); ++i)
    flat[i] = static_cast<uint8_t>(96 + (i / 64 + i % 64) % 32);
  return {{"PLAYPAL", palette},
          {"COLORMAP", colormap},
          {"PNAMES", pnames.data},
          {"TEXTURE1", texture1.data},
          {"P_START", {}},
          {"WALLP", wallPatch()},
          {"P_END", {}},
          {"F_START", {}},
          {"FLOOR", flat},
          {"CEIL", flat},
          {"F_END", {}}};
}

}  // namespace gamecomic::world::testing
