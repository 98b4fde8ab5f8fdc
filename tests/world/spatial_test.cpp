// Spatial queries, mesh, zones and navigation on a small synthetic map whose answers are known.
#include "world/spatial.h"

#include <catch2/catch.hpp>

#include "world/mesh.h"
#include "world/wad_builder.h"
#include "world/zones.h"

namespace gamecomic::world {
namespace {

using testing::makeWad;
using testing::SyntheticMap;

Map syntheticMap(const SyntheticMap& source = {}) {
  return readMap(Wad::fromBytes("test.wad", makeWad(source.lumps())), "MAP01");
}

TEST_CASE("the sector at a point is found inside, on the raised box and outside the map") {
  const Spatial spatial(syntheticMap());
  CHECK(spatial.sectorAt({100, 100}) == 0);
  CHECK(spatial.sectorAt({256, 256}) == 1);
  CHECK(spatial.sectorAt({500, 10}) == 0);
  CHECK(spatial.sectorAt({-10, 50}) == kNoIndex);
  CHECK(spatial.sectorAt({600, 600}) == kNoIndex);
  CHECK(spatial.floorAt({256, 256}) == 64);
  CHECK(spatial.ceilingAt({100, 100}) == 128);
  CHECK_FALSE(spatial.floorAt({-5, -5}).has_value());
}

TEST_CASE("line of sight is blocked by a raised floor below its top and passes above it") {
  const Spatial spatial(syntheticMap());
  CHECK_FALSE(spatial.lineOfSight({50, 256, 40}, {450, 256, 40}));
  CHECK(spatial.lineOfSight({50, 256, 100}, {450, 256, 100}));
  CHECK(spatial.lineOfSight({50, 100, 40}, {450, 100, 40}));
}

TEST_CASE("line of sight is blocked by a one-sided wall") {
  const Spatial spatial(syntheticMap());
  CHECK_FALSE(spatial.lineOfSight({100, 100, 40}, {-50, 100, 40}));
}

TEST_CASE("a move into a wall stops a radius short of it") {
  const Spatial spatial(syntheticMap());
  const MoveResult result = spatial.move({100, 100, 0}, {600, 0}, Body{});
  CHECK(result.blocked);
  CHECK(result.blockingLine == 2);
  CHECK(result.position.x <= 512 - kPlayerRadius);
  CHECK(result.position.x > 512 - 2 * kPlayerRadius);
  CHECK(result.position.y == 100);
}

TEST_CASE("a step higher than 24 units blocks a walker and a lower one is climbed") {
  Spatial spatial(syntheticMap());
  const MoveResult blocked = spatial.move({100, 256, 0}, {200, 0}, Body{});
  CHECK(blocked.blocked);
  CHECK(blocked.blockingLine == 7);
  CHECK(blocked.position.x <= 192 - kPlayerRadius);
  spatial.setHeights(1, {16, 128});
  const MoveResult climbed = spatial.move({100, 256, 0}, {156, 0}, Body{});
  CHECK_FALSE(climbed.blocked);
  CHECK(climbed.position.x == Approx(256));
  CHECK(climbed.position.z == 16);
}

TEST_CASE("a low ceiling stops a walker that is too tall for it") {
  Spatial spatial(syntheticMap());
  spatial.setHeights(1, {0, 40});
  CHECK_FALSE(spatial.fits({256, 256, 0}, Body{}));
  CHECK(spatial.fits({256, 256, 0}, Body{.radius = 16, .height = 32}));
}

TEST_CASE("the lines a segment crosses come in order with the side it starts on") {
  const Spatial spatial(syntheticMap());
  const auto crossed = spatial.crossings({100, 256}, {400, 256});
  REQUIRE(crossed.size() == 2);
  CHECK(crossed[0].linedef == 7);
  CHECK(crossed[0].fromFront);
  CHECK(crossed[1].linedef == 5);
  CHECK_FALSE(crossed[1].fromFront);
  CHECK(crossed[0].t < crossed[1].t);
}

TextureSet syntheticTextures() {
  TextureSet set;
  for (const char* name : {"WALL", "FLOOR", "CEIL"}) {
    Texture t;
    t.name = name;
    t.width = 64;
    t.height = std::string(name) == "WALL" ? 128 : 64;
    set.textures.push_back(t);
  }
  set.wallIds["WALL"] = 0;
  set.flatIds["FLOOR"] = 1;
  set.flatIds["CEIL"] = 2;
  return set;
}

TEST_CASE("the mesh covers each sector's floor and draws walls where the heights differ") {
  const Map map = syntheticMap();
  const Mesh mesh = buildMesh(map, syntheticTextures());
  const auto area = floorAreaBySector(mesh, map.sectors.size());
  CHECK(area[0] == Approx(512.0 * 512 - 128.0 * 128));
  CHECK(area[1] == Approx(128.0 * 128));
  int middles = 0, lowers = 0, others = 0;
  for (WallPart part : mesh.trianglePart) {
    if (part == WallPart::kMiddle)
      ++middles;
    else if (part == WallPart::kLower)
      ++lowers;
    else if (part != WallPart::kNone)
      ++others;
  }
  CHECK(middles == 8);
  CHECK(lowers == 8);
  CHECK(others == 0);
  CHECK(mesh.indices.size() % 3 == 0);
  CHECK(mesh.triangleSector.size() == mesh.indices.size() / 3);
}

TEST_CASE("wall texture coordinates follow Doom's pegging and face the sidedef's side") {
  const Map map = syntheticMap();
  const Mesh mesh = buildMesh(map, syntheticTextures());
  bool sawLower = false, sawMiddle = false;
  for (size_t t = 0; t < mesh.trianglePart.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const MeshVertex& v = mesh.vertices[mesh.indices[t * 3 + k]];
      if (mesh.trianglePart[t] == WallPart::kLower && mesh.triangleLinedef[t] == 4) {
        // Lower texture pegged to the higher floor: row 0 at z = 64, and the wall faces south.
        CHECK(v.uv[1] == Approx(64 - v.position[2]));
        CHECK(v.normal[1] == Approx(-1));
        sawLower = true;
      }
      if (mesh.trianglePart[t] == WallPart::kMiddle && mesh.triangleLinedef[t] == 0) {
        // One-sided middle pegged to the ceiling; the line runs north at x = 0, facing east.
        CHECK(v.uv[1] == Approx(128 - v.position[2]));
        CHECK(v.uv[0] == Approx(v.position[1]));
        CHECK(v.normal[0] == Approx(1));
        sawMiddle = true;
      }
    }
  }
  CHECK(sawLower);
  CHECK(sawMiddle);
}

TEST_CASE("triangles wind counter-clockwise seen from the side their normal faces") {
  const Mesh mesh = buildMesh(syntheticMap(), syntheticTextures());
  for (size_t t = 0; t < mesh.indices.size() / 3; ++t) {
    const MeshVertex& a = mesh.vertices[mesh.indices[t * 3]];
    const MeshVertex& b = mesh.vertices[mesh.indices[t * 3 + 1]];
    const MeshVertex& c = mesh.vertices[mesh.indices[t * 3 + 2]];
    double e1[3], e2[3];
    for (int i = 0; i < 3; ++i) {
      e1[i] = b.position[i] - a.position[i];
      e2[i] = c.position[i] - a.position[i];
    }
    const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                         e1[0] * e2[1] - e1[1] * e2[0]};
    CHECK(n[0] * a.normal[0] + n[1] * a.normal[1] + n[2] * a.normal[2] > 0);
  }
}

TEST_CASE(
    "a line with a door special makes its back sector a door that opens to the lowest ceiling") {
  SyntheticMap source;
  source.lines[4].special = 1;
  source.sectors[1] = {0, 0, "FLOOR", "CEIL", 160, 0, 0};
  const auto motions = sectorMotions(syntheticMap(source));
  CHECK(motions[1].door);
  CHECK_FALSE(motions[0].door);
  CHECK(motions[1].openCeiling == 124);
}

TEST_CASE("a box too high to climb is its own zone, reached only by dropping off it") {
  const Map map = syntheticMap();
  const auto motions = sectorMotions(map);
  const Zones zones = buildZones(map, motions);
  REQUIRE(zones.zones.size() == 2);
  CHECK(zones.zones[0].id == "z0");
  CHECK(zones.zones[1].id == "z1");
  CHECK(zones.zoneOfSector == std::vector<int>{0, 1});
  CHECK(zones.zones[0].name != zones.zones[1].name);
  REQUIRE(zones.passages.size() == 1);
  CHECK(zones.passages[0].kind == PassageKind::kOpening);
  CHECK(zones.passages[0].linedefs.size() == 4);

  const NavGraph nav = buildNavGraph(map, motions);
  const Spatial spatial(map);
  const int onFloor = nav.nearestNode(spatial, {100, 100, 0});
  const int onBox = nav.nearestNode(spatial, {256, 256, 64});
  REQUIRE(onFloor != kNoIndex);
  REQUIRE(onBox != kNoIndex);
  CHECK(nav.nodes[onBox].position.z == 64);
  CHECK(nav.path(onFloor, onBox).empty());
  const auto down = nav.path(onBox, onFloor);
  REQUIRE(down.size() >= 2);
  CHECK(down.front() == onBox);
  CHECK(down.back() == onFloor);
}

TEST_CASE("a sunken nukage floor is its own zone, named the nukage pool") {
  SyntheticMap source;
  source.sectors[1] = {-16, 128, "NUKAGE1", "CEIL", 160, 0, 0};
  const Map map = syntheticMap(source);
  const Zones zones = buildZones(map, sectorMotions(map));
  REQUIRE(zones.zones.size() == 2);
  CHECK(zones.zones[0].name == "the starting room");
  CHECK(zones.zones[1].name == "the nukage pool");
  REQUIRE(zones.passages.size() == 1);
  CHECK(zones.passages[0].kind == PassageKind::kOpening);
}

TEST_CASE("a roofed box in an open-air yard is passed through an outdoor passage") {
  SyntheticMap source;
  source.sectors[0].ceilingFlat = "F_SKY1";
  source.sectors[1] = {0, 128, "FLOOR", "CEIL", 160, 0, 0};
  source.things.clear();
  const Map map = syntheticMap(source);
  const Zones zones = buildZones(map, sectorMotions(map));
  REQUIRE(zones.zones.size() == 2);
  CHECK(zones.zones[0].outdoor);
  CHECK_FALSE(zones.zones[1].outdoor);
  CHECK(zones.zones[0].name == "the courtyard");
  CHECK(zones.zones[1].name == "the room");
  REQUIRE(zones.passages.size() == 1);
  CHECK(zones.passages[0].kind == PassageKind::kOutdoor);
}

TEST_CASE("a raised floor a walk-over line lowers is reached through a lift link") {
  SyntheticMap source;
  source.lines[4].special = 38;  // W1 lower floor to lowest neighbour
  source.lines[4].tag = 5;
  source.sectors[1].tag = 5;
  const Map map = syntheticMap(source);
  const auto motions = sectorMotions(map);
  CHECK(motions[1].lift);
  CHECK(motions[1].lowFloor == 0);
  const NavGraph nav = buildNavGraph(map, motions);
  const Spatial spatial(map);
  const int onFloor = nav.nearestNode(spatial, {100, 100, 0});
  const int onBox = nav.nearestNode(spatial, {256, 256, 64});
  REQUIRE(onFloor != kNoIndex);
  REQUIRE(onBox != kNoIndex);
  const auto up = nav.path(onFloor, onBox);
  REQUIRE(!up.empty());
  bool viaLift = false;
  for (size_t k = 0; k + 1 < up.size(); ++k)
    for (uint32_t e = nav.firstEdge[up[k]]; e < nav.firstEdge[up[k] + 1]; ++e)
      if (nav.edges[e].to == up[k + 1] && nav.edges[e].link == NavLink::kLift) viaLift = true;
  CHECK(viaLift);
}

TEST_CASE("a teleporter line links the floor in front of it to its destination") {
  SyntheticMap source;
  source.lines[0].special = 97;  // WR teleport, on the west wall, facing east
  source.lines[0].tag = 3;
  source.sectors[1].tag = 3;
  source.things.push_back({256, 256, 0, 14, 7});
  const Map map = syntheticMap(source);
  const auto motions = sectorMotions(map);
  const NavGraph nav = buildNavGraph(map, motions);
  const Spatial spatial(map);
  const int onFloor = nav.nearestNode(spatial, {400, 100, 0});
  const int onBox = nav.nearestNode(spatial, {256, 256, 64});
  REQUIRE(onFloor != kNoIndex);
  REQUIRE(onBox != kNoIndex);
  const auto route = nav.path(onFloor, onBox);
  REQUIRE(!route.empty());
  bool teleported = false;
  for (size_t k = 0; k + 1 < route.size(); ++k)
    for (uint32_t e = nav.firstEdge[route[k]]; e < nav.firstEdge[route[k] + 1]; ++e)
      if (nav.edges[e].to == route[k + 1] && nav.edges[e].link == NavLink::kTeleport) {
        teleported = true;
        CHECK(nav.edges[e].linedef == 0);
        CHECK(nav.nodes[route[k]].position.x < 48);
      }
  CHECK(teleported);
}

TEST_CASE("a door sector joins a room and the passage through it is a door") {
  SyntheticMap source;
  for (int line : {4, 5, 6, 7}) source.lines[line].special = 1;
  source.sectors[1] = {0, 0, "FLOOR", "CEIL", 160, 0, 0};
  const Map map = syntheticMap(source);
  const auto motions = sectorMotions(map);
  const Zones zones = buildZones(map, motions);
  CHECK(zones.zones.size() == 1);
  const NavGraph nav = buildNavGraph(map, motions);
  const Spatial spatial(map);
  const int inDoor = nav.nearestNode(spatial, {256, 256, 0});
  REQUIRE(inDoor != kNoIndex);
  bool doorLink = false;
  for (uint32_t e = nav.firstEdge[inDoor]; e < nav.firstEdge[inDoor + 1]; ++e)
    if (nav.edges[e].link == NavLink::kDoor && nav.edges[e].sector == 1) doorLink = true;
  CHECK(doorLink);
}

TEST_CASE("the navigation graph costs what the sectors cover, not the map's extent") {
  // Two stray vertices at Doom's limits stretch the map's bounds to 65534 units square.
  SyntheticMap stray;
  stray.vertexes.push_back({-32767, -32767});
  stray.vertexes.push_back({32767, 32767});
  const Map map = syntheticMap(stray);
  const NavGraph graph = buildNavGraph(map, sectorMotions(map));
  CHECK(graph.columns > 2000);
  CHECK(graph.nodes.size() < 400);  // the 512-unit room, as without the strays
  CHECK(graph.nodes.size() ==
        buildNavGraph(syntheticMap(), sectorMotions(syntheticMap())).nodes.size());

  // A room that truly spans them is more ground than the bots can be given a way over.
  SyntheticMap huge;
  for (auto& [x, y] : huge.vertexes) {
    if (x == 512) x = 32767;
    if (y == 512) y = 32767;
    if (x == 0) x = -32767;
    if (y == 0) y = -32767;
  }
  const Map vast = syntheticMap(huge);
  CHECK_THROWS_WITH(buildNavGraph(vast, sectorMotions(vast)),
                    Catch::StartsWith("MAP01: its sectors span more than 1000000 points"));
}

}  // namespace
}  // namespace gamecomic::world
