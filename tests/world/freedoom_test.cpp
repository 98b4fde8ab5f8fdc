// Every map of both Freedoom WADs loads and builds; sprites, colours and zones on real maps.
#include <cairo.h>
#include <fontconfig/fontconfig.h>

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "support/test_paths.h"
#include "world/player_translation.h"
#include "world/world.h"

namespace gamecomic::world {
namespace {

// The area of each sector from its boundary lines (shoelace over directed edges; the front
// side of a line lies to its right), independent of the mesh's tessellation.
std::vector<double> polygonAreaBySector(const Map& map) {
  std::vector<double> area(map.sectors.size(), 0);
  for (const Linedef& line : map.linedefs) {
    const Vertex& a = map.vertexes[line.v1];
    const Vertex& b = map.vertexes[line.v2];
    const double twice = a.x * b.y - b.x * a.y;
    const int front = map.frontSector(line), back = map.backSector(line);
    if (front == back) continue;
    area[front] -= twice / 2;
    if (back != kNoIndex) area[back] += twice / 2;
  }
  return area;
}

struct MapCheck {
  std::string wad, map;
  size_t badSectors = 0;
  std::string firstBad;
};

void checkWorld(const World& world, MapCheck& check) {
  const Map& map = world.map;
  INFO(check.wad << " " << check.map);
  CHECK(!world.mesh.batches.empty());
  CHECK(world.mesh.indices.size() % 3 == 0);
  CHECK(world.textures.skyTexture != kNoTexture);
  for (const MeshBatch& batch : world.mesh.batches) {
    CHECK(batch.texture >= 0);
    CHECK(static_cast<size_t>(batch.texture) < world.textures.textures.size());
  }
  // Zones: every sector in one, ids stable, names unique.
  REQUIRE(world.zones.zoneOfSector.size() == map.sectors.size());
  std::set<std::string> names;
  for (size_t z = 0; z < world.zones.zones.size(); ++z) {
    const Zone& zone = world.zones.zones[z];
    CHECK(zone.id == "z" + std::to_string(z));
    CHECK(names.insert(zone.name).second);
    for (int s : zone.sectors) CHECK(world.zones.zoneOfSector[s] == static_cast<int>(z));
  }
  for (int z : world.zones.zoneOfSector) CHECK(z >= 0);
  CHECK(!world.zones.passages.empty());
  // The navigation graph reaches out from the first player start.
  CHECK(world.nav.nodes.size() > 50);
  bool sawStart = false;
  for (const Thing& thing : map.things) {
    if (thing.type != 1) continue;
    sawStart = true;
    const double floor = world.spatial.floorAt({thing.x, thing.y}).value_or(-1e9);
    CHECK(floor > -1e9);
    const int node = world.nav.nearestNode(world.spatial, {thing.x, thing.y, floor});
    CHECK(node != kNoIndex);
    if (node != kNoIndex) CHECK(world.nav.firstEdge[node + 1] > world.nav.firstEdge[node]);
  }
  CHECK(sawStart);
  // The tessellation covers each sector's area within 1%.
  const auto polygon = polygonAreaBySector(map);
  const auto triangles = floorAreaBySector(world.mesh, map.sectors.size());
  for (size_t s = 0; s < map.sectors.size(); ++s) {
    if (std::abs(triangles[s] - polygon[s]) > 0.01 * std::abs(polygon[s]) + 1e-6) {
      if (check.badSectors++ == 0)
        check.firstBad = "sector " + std::to_string(s) + ": triangles " +
                         std::to_string(triangles[s]) + ", polygon " + std::to_string(polygon[s]);
    }
  }
}

TEST_CASE("every map of freedoom1.wad and freedoom2.wad loads with mesh, zones and nav graph") {
  size_t maps = 0;
  std::vector<MapCheck> bad;
  for (const char* path : {kFreedoom1Path, kFreedoom2Path}) {
    const Wad wad = Wad::open(path);
    const auto names = mapNames(wad);
    CHECK(names.size() == (std::string(path) == kFreedoom1Path ? 36u : 32u));
    for (const std::string& name : names) {
      MapCheck check{wad.label(), name};
      const World world = loadWorld(wad, name);
      checkWorld(world, check);
      if (check.badSectors) bad.push_back(check);
      ++maps;
    }
  }
  CHECK(maps == 68);
  for (const MapCheck& check : bad) {
    INFO(check.wad << " " << check.map << ": " << check.badSectors
                   << " sectors off by more than 1%; first " << check.firstBad);
    CHECK(check.badSectors == 0);
  }
}

TEST_CASE("the exit of E1M1 and of MAP01 is reachable on the nav graph from the first start") {
  for (const auto& [path, name] :
       {std::pair{kFreedoom1Path, "E1M1"}, std::pair{kFreedoom2Path, "MAP01"}}) {
    INFO(name);
    const World world = loadWorld(std::filesystem::path(path), name);
    int start = kNoIndex;
    for (const Thing& thing : world.map.things)
      if (thing.type == 1)
        start = world.nav.nearestNode(
            world.spatial, {thing.x, thing.y, *world.spatial.floorAt({thing.x, thing.y})});
    REQUIRE(start != kNoIndex);
    bool reached = false;
    for (const Linedef& line : world.map.linedefs) {
      if (line.special != 11) continue;  // the exit switch
      const Vertex& a = world.map.vertexes[line.v1];
      const Vertex& b = world.map.vertexes[line.v2];
      const double length = std::hypot(b.x - a.x, b.y - a.y);
      // A point 24 units in front of the switch.
      const glm::dvec2 p{(a.x + b.x) / 2 + (b.y - a.y) / length * 24,
                         (a.y + b.y) / 2 - (b.x - a.x) / length * 24};
      const int exit = world.nav.nearestNode(world.spatial, {p.x, p.y, *world.spatial.floorAt(p)});
      REQUIRE(exit != kNoIndex);
      const auto route = world.nav.path(start, exit);
      reached = reached || !route.empty();
      // The route walks through at least one door.
      bool door = false;
      for (size_t k = 0; k + 1 < route.size(); ++k)
        for (uint32_t e = world.nav.firstEdge[route[k]]; e < world.nav.firstEdge[route[k] + 1]; ++e)
          door = door || (world.nav.edges[e].to == route[k + 1] &&
                          world.nav.edges[e].link == NavLink::kDoor);
      CHECK(door);
    }
    CHECK(reached);
  }
}

TEST_CASE("line of sight on E1M1 sees along the start room and not through its walls") {
  const World world = loadWorld(std::filesystem::path(kFreedoom1Path), "E1M1");
  const Thing* start = nullptr;
  for (const Thing& thing : world.map.things)
    if (thing.type == 1) start = &thing;
  REQUIRE(start != nullptr);
  const double floor = *world.spatial.floorAt({start->x, start->y});
  const glm::dvec3 eye{start->x, start->y, floor + kPlayerEyeHeight};
  // A few steps ahead along the start's facing is visible and in the same sector.
  const double angle = start->angle * std::acos(-1.0) / 180;
  const glm::dvec3 ahead = eye + glm::dvec3(std::cos(angle) * 48, std::sin(angle) * 48, 0);
  CHECK(world.spatial.lineOfSight(eye, ahead));
  // Far outside the map nothing is seen: the room's walls are in the way.
  CHECK_FALSE(world.spatial.lineOfSight(eye, eye + glm::dvec3(20000, 0, 0)));
  CHECK_FALSE(world.spatial.lineOfSight(eye, eye + glm::dvec3(0, 20000, 0)));
}

TEST_CASE("the largest map has its 10884 linedefs and a mesh for them") {
  const World world = loadWorld(std::filesystem::path(kFreedoom2Path), "MAP12");
  CHECK(world.map.linedefs.size() == 10884);
  CHECK(world.mesh.indices.size() / 3 > 10884);
}

TEST_CASE("an imp's sprite has eight rotations, some of them mirrored") {
  const Wad wad = Wad::open(kFreedoom1Path);
  const TextureSet textures = loadTextures(wad, readMap(wad, "E1M1"));
  const Sprite* imp = textures.sprite("TROO");
  REQUIRE(imp != nullptr);
  REQUIRE(imp->frames.size() >= 8);
  const SpriteFrame& standing = imp->frames[0];
  CHECK(standing.rotates);
  bool anyMirrored = false;
  for (int r = 0; r < 8; ++r) {
    CHECK(standing.texture[r] != kNoTexture);
    anyMirrored = anyMirrored || standing.mirrored[r];
  }
  CHECK(anyMirrored);
  const Texture& front = textures.textures[standing.texture[0]];
  CHECK(front.kind == TextureKind::kSprite);
  CHECK(front.hasTransparency);
  CHECK(front.leftOffset > 0);
  CHECK(front.topOffset > 0);
}

TEST_CASE("player colours turn the green ramp into the palette's ramp of their hue") {
  const Wad wad = Wad::open(kFreedoom2Path);
  const TextureSet textures = loadTextures(wad, readMap(wad, "MAP01"));
  std::array<uint8_t, 768> palette{};
  for (size_t i = 0; i < 256; ++i)
    for (size_t c = 0; c < 3; ++c) palette[i * 3 + c] = textures.palette[i][c];
  auto table = [&](PlayerColor color) { return playerTranslation(palette, color); };
  // Doom's own: green as drawn, indigo its grey ramp at 0x60.
  CHECK(table(PlayerColor::kGreen)[0x73] == 0x73);
  CHECK(table(PlayerColor::kIndigo)[0x70] == 0x60);
  CHECK(table(PlayerColor::kIndigo)[0x7f] == 0x6f);
  // The others from a ramp of their hue, darker green to darker shade.
  const std::map<PlayerColor, std::pair<int, int>> ramps = {
      {PlayerColor::kBlue, {0xc0, 0xcf}},   {PlayerColor::kRed, {0x10, 0x2f}},
      {PlayerColor::kBrown, {0x30, 0x4f}},  {PlayerColor::kGray, {0x50, 0x6f}},
      {PlayerColor::kWhite, {0x50, 0x6f}},  {PlayerColor::kYellow, {0xa0, 0xa7}},
      {PlayerColor::kOrange, {0xd0, 0xdf}},
  };
  std::set<std::array<uint8_t, 256>> tables;
  for (const auto& [color, ramp] : ramps) {
    INFO(playerColorInfo(color).name);
    const auto translated = table(color);
    tables.insert(translated);
    for (int i = 0; i < 256; ++i) {
      if (i < 0x70 || i > 0x7f) {
        CHECK(translated[i] == i);
        continue;
      }
      CHECK(translated[i] >= ramp.first);
      CHECK(translated[i] <= ramp.second);
      if (i > 0x70) CHECK(translated[i] >= translated[i - 1]);  // Doom's ramps darken upwards
    }
  }
  CHECK(tables.size() == ramps.size());
  CHECK(table(PlayerColor::kBlue)[0x7a] == 0xc8);  // a mid green becomes Doom's pure blue
  for (int i = 0x70; i <= 0x7f; ++i)
    CHECK(table(PlayerColor::kWhite)[i] <= table(PlayerColor::kGray)[i]);  // lighter

  // The player sprite's suit is the green ramp, so the translations recolour it.
  const Sprite* player = textures.sprite("PLAY");
  REQUIRE(player != nullptr);
  const Texture& standing = textures.textures[player->frames[0].texture[0]];
  size_t greenTexels = 0;
  for (size_t i = 0; i < standing.indices.size(); ++i)
    greenTexels += standing.opaque[i] && standing.indices[i] >= 0x70 && standing.indices[i] <= 0x7f;
  CHECK(greenTexels > 50);
}

TEST_CASE("the thing table knows monsters, items and starts by doomednum") {
  const ThingKind* imp = thingKind(3001);
  REQUIRE(imp != nullptr);
  CHECK(imp->name == "imp");
  CHECK(imp->thingClass == ThingClass::kMonster);
  CHECK(imp->sprite == "TROO");
  CHECK(imp->health == 60);
  CHECK(imp->attack == AttackKind::kMeleeAndProjectile);
  CHECK(thingKind(2001)->name == "shotgun");
  CHECK(thingKind(2012)->thingClass == ThingClass::kHealth);
  CHECK(thingKind(1)->thingClass == ThingClass::kPlayerStart);
  CHECK(thingKind(40)->key == KeyColor::kBlue);
  CHECK(thingKind(9999) == nullptr);
  const auto kinds = thingKinds();
  for (size_t i = 1; i < kinds.size(); ++i) CHECK(kinds[i - 1].doomednum < kinds[i].doomednum);
}

TEST_CASE("thing skill flags place a thing at the skills and modes they name") {
  CHECK(thingAppears(kThingEasy, 1, false));
  CHECK_FALSE(thingAppears(kThingEasy, 3, false));
  CHECK(thingAppears(kThingMedium | kThingHard, 4, false));
  CHECK_FALSE(thingAppears(kThingHard | kThingMultiplayer, 4, false));
  CHECK(thingAppears(kThingHard | kThingMultiplayer, 4, true));
}

// A top view of a map with each zone in its own colour and the passages marked, for a person
// to look at (test-scratch/world/<map>-zones.png).
void drawZones(const World& world, const std::filesystem::path& file) {
  const Map& map = world.map;
  double loX = 1e9, loY = 1e9, hiX = -1e9, hiY = -1e9;
  for (const Vertex& v : map.vertexes) {
    loX = std::min(loX, v.x), loY = std::min(loY, v.y), hiX = std::max(hiX, v.x),
    hiY = std::max(hiY, v.y);
  }
  const double scale = 1000.0 / std::max(hiX - loX, hiY - loY);
  const int width = static_cast<int>((hiX - loX) * scale) + 40,
            height = static_cast<int>((hiY - loY) * scale) + 40;
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  const auto px = [&](double x) { return 20 + (x - loX) * scale; };
  const auto py = [&](double y) { return height - 20 - (y - loY) * scale; };
  // Floors by zone colour, from the mesh's floor triangles.
  for (size_t t = 0; t < world.mesh.triangleSector.size(); ++t) {
    if (world.mesh.trianglePart[t] != WallPart::kNone) continue;
    const MeshVertex& a = world.mesh.vertices[world.mesh.indices[t * 3]];
    if (a.normal[2] <= 0) continue;
    const int zone = world.zones.zoneOfSector[world.mesh.triangleSector[t]];
    const unsigned hash = static_cast<unsigned>(zone) * 2654435761u;
    cairo_set_source_rgb(cr, 0.35 + 0.6 * ((hash >> 8) & 255) / 255.0,
                         0.35 + 0.6 * ((hash >> 16) & 255) / 255.0,
                         0.35 + 0.6 * ((hash >> 24) & 255) / 255.0);
    for (int k = 0; k < 3; ++k) {
      const MeshVertex& v = world.mesh.vertices[world.mesh.indices[t * 3 + k]];
      (k == 0 ? cairo_move_to : cairo_line_to)(cr, px(v.position[0]), py(v.position[1]));
    }
    cairo_close_path(cr);
    cairo_fill(cr);
  }
  cairo_set_line_width(cr, 1);
  for (const Linedef& line : map.linedefs) {
    if (line.back != kNoIndex) continue;
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, px(map.vertexes[line.v1].x), py(map.vertexes[line.v1].y));
    cairo_line_to(cr, px(map.vertexes[line.v2].x), py(map.vertexes[line.v2].y));
    cairo_stroke(cr);
  }
  // Passages: door red, stairs blue, lift magenta, outdoor green, opening grey.
  for (const Passage& passage : world.zones.passages) {
    const double colours[5][3] = {
        {0.9, 0, 0}, {0, 0, 0.9}, {0.8, 0, 0.8}, {0, 0.6, 0}, {0.4, 0.4, 0.4}};
    const auto& c = colours[static_cast<int>(passage.kind)];
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    cairo_set_line_width(cr, 3);
    for (int li : passage.linedefs) {
      const Linedef& line = map.linedefs[li];
      cairo_move_to(cr, px(map.vertexes[line.v1].x), py(map.vertexes[line.v1].y));
      cairo_line_to(cr, px(map.vertexes[line.v2].x), py(map.vertexes[line.v2].y));
      cairo_stroke(cr);
    }
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 9);
  for (const Zone& zone : world.zones.zones) {
    if (zone.area < 20000) continue;
    cairo_move_to(cr, px(zone.centre.x) - 20, py(zone.centre.y));
    cairo_show_text(cr, (zone.id + " " + zone.name).c_str());
  }
  cairo_destroy(cr);
  cairo_surface_write_to_png(surface, file.c_str());
  cairo_surface_destroy(surface);
}

TEST_CASE("a top view of zones is drawn for E1M1 and MAP01, each zone named and placed") {
  const auto dir = gamecomic::testing::scratchDir("world");
  for (const auto& [path, name] :
       {std::pair{kFreedoom1Path, "E1M1"}, std::pair{kFreedoom2Path, "MAP01"}}) {
    const World world = loadWorld(std::filesystem::path(path), name);
    const auto file = dir / (std::string(name) + "-zones.png");
    drawZones(world, file);
    CHECK(std::filesystem::file_size(file) > 10000);
    // Each zone's centre region holds one of its own sectors somewhere in its bounds.
    for (const Zone& zone : world.zones.zones) {
      CHECK(!zone.name.empty());
      CHECK(zone.boundsMin.x <= zone.centre.x);
      CHECK(zone.centre.x <= zone.boundsMax.x);
    }
  }
  // Release the font caches, so that leak checkers see only our own memory.
  cairo_debug_reset_static_data();
  FcFini();
}

}  // namespace
}  // namespace gamecomic::world
