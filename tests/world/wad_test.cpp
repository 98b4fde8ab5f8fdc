// WAD and map reading: corrupt bytes are refused with a message naming the lump.
#include "world/wad.h"

#include <catch2/catch.hpp>

#include "world/map.h"
#include "world/textures.h"
#include "world/wad_builder.h"
#include "world/wad_search.h"
#include "world/world.h"

namespace gamecomic::world {
namespace {

using testing::Bytes;
using testing::LumpBytes;
using testing::makeWad;
using testing::SyntheticMap;

std::string errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

Map readBytes(const std::vector<uint8_t>& bytes, const std::string& mapName = "MAP01") {
  return readMap(Wad::fromBytes("test.wad", bytes), mapName);
}

TEST_CASE("a well-formed synthetic map reads back its records") {
  const Map map = readBytes(makeWad(SyntheticMap().lumps()));
  CHECK(map.name == "MAP01");
  CHECK(map.vertexes.size() == 8);
  CHECK(map.linedefs.size() == 8);
  CHECK(map.sidedefs.size() == 12);
  REQUIRE(map.sectors.size() == 2);
  CHECK(map.sectors[1].floorHeight == 64);
  CHECK(map.sectors[0].floorFlat == "FLOOR");
  CHECK(map.linedefs[0].back == kNoIndex);
  CHECK(map.linedefs[4].back == 5);
  CHECK(map.backSector(map.linedefs[4]) == 1);
  REQUIRE(map.things.size() == 1);
  CHECK(map.things[0].type == 1);
  CHECK(map.segs.empty());
}

TEST_CASE("a file shorter than a WAD header is refused") {
  const std::string message = errorOf([] { Wad::fromBytes("short.wad", {'P', 'W', 'A', 'D', 0}); });
  CHECK(message == "short.wad: lump header: the file is 5 bytes, shorter than a WAD header (12)");
}

TEST_CASE("a file that is not a WAD is refused") {
  CHECK_THAT(errorOf([] { Wad::fromBytes("x.wad", std::vector<uint8_t>(16, 'x')); }),
             Catch::Contains("not a WAD file"));
}

TEST_CASE("a truncated directory is refused naming the directory") {
  auto bytes = makeWad(SyntheticMap().lumps());
  bytes.resize(bytes.size() - 10);
  CHECK_THAT(errorOf([&] { Wad::fromBytes("cut.wad", bytes); }),
             Catch::StartsWith("cut.wad: lump directory: the directory of 6 lumps") &&
                 Catch::Contains("truncated"));
}

TEST_CASE("a lump that runs past the end of the file is refused naming the lump") {
  auto bytes = makeWad(SyntheticMap().lumps());
  // Directory entry 2 is LINEDEFS: make its size reach past the end.
  const size_t directory =
      bytes[8] | bytes[9] << 8 | bytes[10] << 16 | static_cast<size_t>(bytes[11]) << 24;
  const size_t sizeAt = directory + 2 * 16 + 4;
  bytes[sizeAt] = 0xff;
  bytes[sizeAt + 1] = 0xff;
  CHECK_THAT(errorOf([&] { Wad::fromBytes("long.wad", bytes); }),
             Catch::StartsWith("long.wad: lump LINEDEFS: lump 2 (") &&
                 Catch::Contains("runs past the end of the file"));
}

TEST_CASE("a map without its SECTORS lump is refused naming the lump and the map") {
  auto lumps = SyntheticMap().lumps();
  lumps.pop_back();
  CHECK(errorOf([&] { readBytes(makeWad(lumps)); }) ==
        "test.wad: lump SECTORS of MAP01: the map has no such lump");
}

TEST_CASE("a LINEDEFS lump that is not a whole number of records is refused") {
  auto lumps = SyntheticMap().lumps();
  lumps[2].data.push_back(0);
  CHECK(errorOf([&] { readBytes(makeWad(lumps)); }) ==
        "test.wad: lump LINEDEFS of MAP01: its size 113 is not a whole number of 14-byte records");
}

TEST_CASE("a linedef naming a vertex out of range is refused") {
  SyntheticMap map;
  map.lines[3].v2 = 40;
  CHECK(errorOf([&] { readBytes(makeWad(map.lumps())); }) ==
        "test.wad: lump LINEDEFS of MAP01: linedef 3 names vertex 40 but there are 8 vertexes");
}

TEST_CASE("a linedef naming a sidedef out of range is refused") {
  SyntheticMap map;
  map.lines[5].back = 99;
  CHECK(errorOf([&] { readBytes(makeWad(map.lumps())); }) ==
        "test.wad: lump LINEDEFS of MAP01: linedef 5 names sidedef 99 but there are 12 sidedefs");
}

TEST_CASE("a sidedef naming a sector out of range is refused") {
  SyntheticMap map;
  map.sides[7].sector = 2;
  CHECK(errorOf([&] { readBytes(makeWad(map.lumps())); }) ==
        "test.wad: lump SIDEDEFS of MAP01: sidedef 7 names sector 2 but there are 2 sectors");
}

TEST_CASE("a map that is not in the WAD is refused with the nearest map name") {
  CHECK(errorOf([&] { readBytes(makeWad(SyntheticMap().lumps()), "MAP02"); }) ==
        "test.wad: no map MAP02 (did you mean 'MAP01'?)");
}

TEST_CASE("a missing WAD file is refused naming the path") {
  CHECK_THAT(errorOf([] { Wad::open("/nonexistent/none.wad"); }),
             Catch::Contains("no such WAD file /nonexistent/none.wad"));
}

TEST_CASE("a device or a pipe given as a WAD is refused as such, not as missing") {
  CHECK_THAT(errorOf([] { Wad::open("/dev/zero"); }),
             Catch::Contains("/dev/zero: is not a regular file"));
  CHECK_THAT(
      errorOf([] {
        findWad("/dev/zero", "", {"session.xml", 3});
      }),
      Catch::Contains("session.xml:3: the WAD '/dev/zero' is /dev/zero, not a regular file"));
}

TEST_CASE("a missing Freedoom WAD is refused naming the Debian package") {
  CHECK_THAT(errorOf([] { Wad::open("/nonexistent/freedoom2.wad"); }),
             Catch::Contains("install the Debian package freedoom"));
}

TEST_CASE("map names are listed in directory order") {
  auto lumps = SyntheticMap().lumps("E1M2");
  const auto more = SyntheticMap().lumps("E1M1");
  lumps.insert(lumps.end(), more.begin(), more.end());
  CHECK(mapNames(Wad::fromBytes("two.wad", makeWad(lumps))) ==
        std::vector<std::string>{"E1M2", "E1M1"});
}

TEST_CASE("a Hexen-format map is refused") {
  auto lumps = SyntheticMap().lumps();
  lumps.push_back({"BEHAVIOR", {0, 0, 0, 0}});
  CHECK(errorOf([&] { readBytes(makeWad(lumps)); }) ==
        "test.wad: lump BEHAVIOR of MAP01: Hexen-format maps are not supported");
}

// The lumps loadTextures needs, with one wall texture "WALL" of a 2x2 patch, and flats.
std::vector<LumpBytes> pictureLumps(std::vector<uint8_t> patch) {
  Bytes playpal, colormap, pnames, texture1, flat;
  for (int i = 0; i < 768; ++i) playpal.u8(i % 256);
  for (int i = 0; i < 34 * 256; ++i) colormap.u8(i % 256);
  pnames.u32(1).name("WALLP");
  texture1.u32(1)
      .u32(8)
      .name("WALL")
      .u32(0)
      .s16(64)
      .s16(64)
      .u32(0)
      .s16(1)
      .s16(0)
      .s16(0)
      .s16(0)
      .s16(1)
      .s16(0);
  for (int i = 0; i < 4096; ++i) flat.u8(7);
  return {{"PLAYPAL", playpal.data},   {"COLORMAP", colormap.data}, {"PNAMES", pnames.data},
          {"TEXTURE1", texture1.data}, {"WALLP", std::move(patch)}, {"F_START", {}},
          {"FLOOR", flat.data},        {"CEIL", flat.data},         {"F_END", {}}};
}

std::vector<uint8_t> twoByTwoPatch() {
  Bytes p;
  p.s16(2).s16(2).s16(0).s16(0).u32(16).u32(23);
  p.u8(0).u8(2).u8(0).u8(5).u8(6).u8(0).u8(0xff);  // column 0: rows 0-1
  p.u8(0).u8(2).u8(0).u8(8).u8(9).u8(0).u8(0xff);  // column 1
  return p.data;
}

TEST_CASE("a wall texture is composed from its patches, texels no patch covers left transparent") {
  auto lumps = SyntheticMap().lumps();
  const auto pictures = pictureLumps(twoByTwoPatch());
  lumps.insert(lumps.end(), pictures.begin(), pictures.end());
  const Wad wad = Wad::fromBytes("pics.wad", makeWad(lumps));
  const TextureSet set = loadTextures(wad, readMap(wad, "MAP01"));
  const int wall = set.wall("WALL");
  REQUIRE(wall != kNoTexture);
  const Texture& t = set.textures[wall];
  CHECK(t.width == 64);
  CHECK(t.height == 64);
  CHECK(t.indices[0] == 5);
  CHECK(t.indices[1] == 8);
  CHECK(t.indices[64] == 6);
  CHECK(t.opaque[2] == 0);
  CHECK(t.hasTransparency);
  CHECK(t.rgba[3] == 255);
  CHECK(set.flat("FLOOR") != kNoTexture);
  CHECK(set.textures[set.flat("FLOOR")].indices[100] == 7);
}

TEST_CASE("a patch whose column offsets point past its end is refused naming the patch") {
  auto patch = twoByTwoPatch();
  patch[12] = 200;  // column 1 starts at byte 200 of a 30-byte lump
  auto lumps = SyntheticMap().lumps();
  const auto pictures = pictureLumps(patch);
  lumps.insert(lumps.end(), pictures.begin(), pictures.end());
  const Wad wad = Wad::fromBytes("pics.wad", makeWad(lumps));
  CHECK_THAT(
      errorOf([&] { loadTextures(wad, readMap(wad, "MAP01")); }),
      Catch::StartsWith("pics.wad: lump WALLP: reading a byte at byte 200 goes past the end"));
}

TEST_CASE("a texture naming a patch index past PNAMES is refused naming TEXTURE1") {
  auto lumps = SyntheticMap().lumps();
  auto pictures = pictureLumps(twoByTwoPatch());
  pictures[3].data[8 + 26] = 3;  // the patch index of WALL's only patch
  lumps.insert(lumps.end(), pictures.begin(), pictures.end());
  const Wad wad = Wad::fromBytes("pics.wad", makeWad(lumps));
  CHECK(errorOf([&] { loadTextures(wad, readMap(wad, "MAP01")); }) ==
        "pics.wad: lump TEXTURE1: texture WALL uses patch 3 but PNAMES has 1");
}

TEST_CASE("a sidedef naming a texture the WAD lacks is refused naming the sidedef") {
  SyntheticMap map;
  map.sides[2].middle = "NOPE";
  auto lumps = map.lumps();
  const auto pictures = pictureLumps(twoByTwoPatch());
  lumps.insert(lumps.end(), pictures.begin(), pictures.end());
  const Wad wad = Wad::fromBytes("pics.wad", makeWad(lumps));
  CHECK(errorOf([&] { loadTextures(wad, readMap(wad, "MAP01")); }) ==
        "pics.wad: lump SIDEDEFS of MAP01: sidedef 2 names texture NOPE, which TEXTURE1/TEXTURE2 "
        "lack");
}

TEST_CASE("a truncated PLAYPAL is refused") {
  auto lumps = SyntheticMap().lumps();
  auto pictures = pictureLumps(twoByTwoPatch());
  pictures[0].data.resize(700);
  lumps.insert(lumps.end(), pictures.begin(), pictures.end());
  const Wad wad = Wad::fromBytes("pics.wad", makeWad(lumps));
  CHECK_THAT(errorOf([&] { loadTextures(wad, readMap(wad, "MAP01")); }),
             Catch::StartsWith("pics.wad: lump PLAYPAL: "));
}

TEST_CASE("a COLORMAP with only the 32 light maps still gives the renderer all 34") {
  auto lumps = testing::drawableLumps();
  const auto map = SyntheticMap().lumps();
  lumps.insert(lumps.end(), map.begin(), map.end());
  const World world = loadWorld(Wad::fromBytes("small.wad", makeWad(lumps)), "MAP01");
  REQUIRE(world.textures.colormaps.size() == 34);
  CHECK(world.textures.colormaps[32] == world.textures.colormaps[0]);
  CHECK(world.textures.colormaps[33] == world.textures.colormaps[31]);
  CHECK_FALSE(world.mesh.indices.empty());
}

}  // namespace
}  // namespace gamecomic::world
