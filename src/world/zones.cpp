// Zones: sectors merged into rooms (most alike first), stairways and lifts kept apart, doors
// joined to a room beside them; passages classified; names from what each zone is and holds.
#include "world/zones.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include "core/math.h"
#include "world/line_specials.h"

namespace gamecomic::world {

namespace {

constexpr double kMaxRoomArea = 1024.0 * 1024.0;  // merging stops when a room gets this big
constexpr double kMaxYardArea = 2048.0 * 2048.0;  // the same outdoors
constexpr double kOutdoorLedge = 64;              // outdoors, ledges this high stay one zone
constexpr double kSmallZoneArea = 128.0 * 128.0;  // smaller zones join a neighbour
constexpr double kMinPassage = kPlayerHeight;

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
};

struct SectorFacts {
  double area = 0;
  glm::dvec2 lo{1e9, 1e9}, hi{-1e9, -1e9};
  bool step = false;
  std::string liquid;  // "nukage", "water", "lava", "blood", "slime" or ""
};

std::string liquidOf(const std::string& flat) {
  if (flat.rfind("NUKAGE", 0) == 0) return "nukage";
  if (flat.rfind("FWATER", 0) == 0) return "water";
  if (flat.rfind("LAVA", 0) == 0) return "lava";
  if (flat.rfind("BLOOD", 0) == 0) return "blood";
  if (flat.rfind("SLIME", 0) == 0) return "slime";
  return "";
}

int priority(PassageKind kind) {
  switch (kind) {
    case PassageKind::kDoor:
      return 4;
    case PassageKind::kLift:
      return 3;
    case PassageKind::kStairs:
      return 2;
    case PassageKind::kOutdoor:
      return 1;
    case PassageKind::kOpening:
      return 0;
  }
  return 0;
}

std::string compass(glm::dvec2 at, glm::dvec2 mapCentre, double mapSize) {
  const glm::dvec2 d = at - mapCentre;
  if (std::hypot(d.x, d.y) < 0.12 * mapSize) return "central";
  static const char* names[8] = {"east", "north-east", "north", "north-west",
                                 "west", "south-west", "south", "south-east"};
  const double angle = std::atan2(d.y, d.x);
  const int octant = static_cast<int>(std::lround(angle / (kPi / 4))) & 7;
  return names[octant];
}

// "the dark hall" + "north" -> "the north dark hall".
std::string qualify(const std::string& name, const std::string& word) {
  return name.rfind("the ", 0) == 0 ? "the " + word + " " + name.substr(4) : word + " " + name;
}

}  // namespace

const char* passageKindName(PassageKind kind) {
  switch (kind) {
    case PassageKind::kDoor:
      return "door";
    case PassageKind::kStairs:
      return "stairs";
    case PassageKind::kLift:
      return "lift";
    case PassageKind::kOutdoor:
      return "outdoor";
    case PassageKind::kOpening:
      return "opening";
  }
  return "?";
}

const Zone* Zones::find(std::string_view id) const {
  for (const Zone& zone : zones)
    if (zone.id == id) return &zone;
  return nullptr;
}

int Zones::zoneAt(const Spatial& spatial, glm::dvec2 point) const {
  const int sector = spatial.sectorAt(point);
  return sector == kNoIndex ? kNoIndex : zoneOfSector[sector];
}

Zones buildZones(const Map& map, const std::vector<SectorMotion>& motions) {
  const size_t sectorCount = map.sectors.size();
  std::vector<SectorFacts> facts(sectorCount);
  for (const Linedef& line : map.linedefs) {
    const Vertex& a = map.vertexes[line.v1];
    const Vertex& b = map.vertexes[line.v2];
    const double twiceArea = a.x * b.y - b.x * a.y;  // the front side lies to the right
    for (int side = 0; side < 2; ++side) {
      const int s = side == 0 ? map.frontSector(line) : map.backSector(line);
      if (s == kNoIndex) continue;
      facts[s].area += (side == 0 ? -twiceArea : twiceArea) / 2;
      facts[s].lo = {std::min({facts[s].lo.x, a.x, b.x}), std::min({facts[s].lo.y, a.y, b.y})};
      facts[s].hi = {std::max({facts[s].hi.x, a.x, b.x}), std::max({facts[s].hi.y, a.y, b.y})};
    }
  }
  for (size_t s = 0; s < sectorCount; ++s) {
    facts[s].area = std::max(facts[s].area, 0.0);
    if (facts[s].lo.x > facts[s].hi.x) facts[s].lo = facts[s].hi = {0, 0};
    facts[s].liquid = liquidOf(map.sectors[s].floorFlat);
  }

  // Adjacent sector pairs: the longest shared line and the widest opening between them.
  struct Adjacency {
    double length = 0;
    double opening = -1e9;  // ceiling - floor of the opening, doors counted open
    bool blocking = false;  // every shared line blocks
  };
  std::map<std::pair<int, int>, Adjacency> adjacent;
  const auto openCeiling = [&](int s) {
    return motions[s].door ? std::max<double>(map.sectors[s].ceilingHeight, motions[s].openCeiling)
                           : map.sectors[s].ceilingHeight;
  };
  for (const Linedef& line : map.linedefs) {
    const int f = map.frontSector(line), b = map.backSector(line);
    if (f == kNoIndex || b == kNoIndex || f == b) continue;
    auto& adj = adjacent[{std::min(f, b), std::max(f, b)}];
    const Vertex& va = map.vertexes[line.v1];
    const Vertex& vb = map.vertexes[line.v2];
    const bool firstLine = adj.length == 0;
    adj.length += std::hypot(vb.x - va.x, vb.y - va.y);
    const double floor = std::max(map.sectors[f].floorHeight, map.sectors[b].floorHeight);
    const double liftFloor =
        std::max(motions[f].lift ? motions[f].lowFloor : map.sectors[f].floorHeight,
                 motions[b].lift ? motions[b].lowFloor : map.sectors[b].floorHeight);
    const double ceiling = std::min(openCeiling(f), openCeiling(b));
    const bool blocks = line.flags & kLineBlocking;
    if (!blocks) adj.opening = std::max(adj.opening, ceiling - std::min(floor, liftFloor));
    adj.blocking = firstLine ? blocks : adj.blocking && blocks;
  }

  // Steps: small sectors with a neighbour a step below and another a step above.
  for (size_t s = 0; s < sectorCount; ++s) {
    if (motions[s].door || motions[s].lift || facts[s].area > 64.0 * 512.0) continue;
    bool below = false, above = false;
    for (const auto& [pair, adj] : adjacent) {
      if (pair.first != static_cast<int>(s) && pair.second != static_cast<int>(s)) continue;
      if (adj.opening < kMinPassage) continue;
      const int other = pair.first == static_cast<int>(s) ? pair.second : pair.first;
      const int diff = map.sectors[other].floorHeight - map.sectors[s].floorHeight;
      if (diff > 0 && diff <= kMaxStep) above = true;
      if (diff < 0 && -diff <= kMaxStep) below = true;
    }
    facts[s].step = below && above;
  }

  // Merge alike neighbours into rooms, most alike first.
  struct Candidate {
    double score;
    int a, b;
  };
  std::vector<Candidate> candidates;
  for (const auto& [pair, adj] : adjacent) {
    const auto [a, b] = pair;
    const Sector& sa = map.sectors[a];
    const Sector& sb = map.sectors[b];
    if (adj.blocking || adj.opening < kMinPassage) continue;
    if (motions[a].door || motions[b].door || motions[a].lift || motions[b].lift) continue;
    if (sa.skyCeiling() != sb.skyCeiling()) continue;
    if (std::abs(sa.floorHeight - sb.floorHeight) > (sa.skyCeiling() ? kOutdoorLedge : kMaxStep))
      continue;
    if (facts[a].step != facts[b].step) continue;
    if ((facts[a].liquid.empty()) != (facts[b].liquid.empty())) continue;
    const double score =
        std::abs(sa.floorHeight - sb.floorHeight) + 0.5 * std::abs(sa.light - sb.light) +
        (sa.floorFlat != sb.floorFlat ? 8 : 0) + (sa.ceilingHeight != sb.ceilingHeight ? 4 : 0) -
        std::min(adj.length, 256.0) / 32;
    candidates.push_back({score, a, b});
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& x, const Candidate& y) { return x.score < y.score; });
  UnionFind rooms(sectorCount);
  std::vector<double> roomArea(sectorCount);
  for (size_t s = 0; s < sectorCount; ++s) roomArea[s] = facts[s].area;
  for (const Candidate& c : candidates) {
    const int ra = rooms.find(c.a), rb = rooms.find(c.b);
    const double cap = map.sectors[c.a].skyCeiling() ? kMaxYardArea : kMaxRoomArea;
    if (ra == rb || roomArea[ra] + roomArea[rb] > cap) continue;
    const int keep = std::min(ra, rb), gone = std::max(ra, rb);
    rooms.parent[gone] = keep;
    roomArea[keep] += roomArea[gone];
  }

  // Doors join the room beside them they share the longest boundary with.
  for (size_t s = 0; s < sectorCount; ++s) {
    if (!motions[s].door) continue;
    int best = kNoIndex;
    double bestLength = -1;
    for (const auto& [pair, adj] : adjacent) {
      if (pair.first != static_cast<int>(s) && pair.second != static_cast<int>(s)) continue;
      const int other = pair.first == static_cast<int>(s) ? pair.second : pair.first;
      if (motions[other].door) continue;
      if (adj.length > bestLength) {
        bestLength = adj.length;
        best = other;
      }
    }
    if (best != kNoIndex) rooms.parent[rooms.find(static_cast<int>(s))] = rooms.find(best);
  }

  // Small plain zones (a ledge, a nook) join the neighbour they share the longest passable
  // boundary with, one of the same indoor or outdoor kind if there is one.
  {
    std::map<int, double> area, skyArea;
    std::map<int, bool> plain;  // no door, lift or stair sector
    for (size_t s = 0; s < sectorCount; ++s) {
      const int root = rooms.find(static_cast<int>(s));
      area[root] += facts[s].area;
      if (map.sectors[s].skyCeiling()) skyArea[root] += facts[s].area;
      if (!plain.count(root)) plain[root] = true;
      if (motions[s].door || motions[s].lift || facts[s].step) plain[root] = false;
    }
    // small root -> neighbour root -> shared length; passable boundaries count far more, so
    // that a nook no one can walk into (a light recess, a window sill) still joins a room.
    // Boundaries with doors and lifts do not count: what lies behind a door stays apart.
    std::map<int, std::map<int, double>> shared;
    for (const auto& [pair, adj] : adjacent) {
      if (motions[pair.first].door || motions[pair.second].door || motions[pair.first].lift ||
          motions[pair.second].lift)
        continue;
      const int ra = rooms.find(pair.first), rb = rooms.find(pair.second);
      if (ra == rb) continue;
      const double weight = (adj.blocking || adj.opening < kMinPassage) ? 1 : 1000;
      if (area[ra] < kSmallZoneArea && plain[ra]) shared[ra][rb] += weight * adj.length;
      if (area[rb] < kSmallZoneArea && plain[rb]) shared[rb][ra] += weight * adj.length;
    }
    for (const auto& [small, neighbours] : shared) {
      const bool outdoor = skyArea[small] > 0.5 * area[small];
      int best = kNoIndex;
      double bestScore = -1;
      for (const auto& [other, length] : neighbours) {
        if (!plain[other] && area[other] < kSmallZoneArea) continue;
        const bool sameKind = (skyArea[other] > 0.5 * area[other]) == outdoor;
        const double score = length + (sameKind ? 1e9 : 0);
        if (score > bestScore) {
          bestScore = score;
          best = other;
        }
      }
      if (best == kNoIndex) continue;
      const int a = rooms.find(small), b = rooms.find(best);
      if (a != b) rooms.parent[std::max(a, b)] = std::min(a, b);
    }
  }

  // Zones in order of their lowest sector.
  Zones zones;
  zones.zoneOfSector.assign(sectorCount, kNoIndex);
  std::map<int, int> zoneOfRoot;
  for (size_t s = 0; s < sectorCount; ++s) {
    const int root = rooms.find(static_cast<int>(s));
    auto [it, added] = zoneOfRoot.try_emplace(root, static_cast<int>(zones.zones.size()));
    if (added) {
      zones.zones.emplace_back();
      zones.zones.back().id = "z" + std::to_string(it->second);
    }
    zones.zoneOfSector[s] = it->second;
    zones.zones[it->second].sectors.push_back(static_cast<int>(s));
  }

  // Facts per zone.
  struct ZoneFacts {
    double skyArea = 0, liquidArea = 0;
    std::map<std::string, double> liquids;
    bool stairway = true, lift = true, door = true;
    int keys = 0;
    KeyColor key = KeyColor::kNone;
    bool exit = false, teleporter = false, start = false;
    int monsters = 0;
    std::string treasure;  // the most notable pick-up: a weapon, armour or a power-up
    int treasureRank = 0;
  };
  std::vector<ZoneFacts> zf(zones.zones.size());
  glm::dvec2 mapLo{1e9, 1e9}, mapHi{-1e9, -1e9};
  for (Zone& zone : zones.zones) {
    const int z = static_cast<int>(&zone - zones.zones.data());
    double lightSum = 0, floorSum = 0, weight = 0;
    glm::dvec2 centreSum{0, 0};
    zone.boundsMin = {1e9, 1e9};
    zone.boundsMax = {-1e9, -1e9};
    for (int s : zone.sectors) {
      const Sector& sector = map.sectors[s];
      const double w = std::max(facts[s].area, 1.0);
      zone.area += facts[s].area;
      weight += w;
      lightSum += w * sector.light;
      floorSum += w * sector.floorHeight;
      centreSum += w * (facts[s].lo + facts[s].hi) * 0.5;
      zone.boundsMin = {std::min(zone.boundsMin.x, facts[s].lo.x),
                        std::min(zone.boundsMin.y, facts[s].lo.y)};
      zone.boundsMax = {std::max(zone.boundsMax.x, facts[s].hi.x),
                        std::max(zone.boundsMax.y, facts[s].hi.y)};
      if (sector.skyCeiling()) zf[z].skyArea += facts[s].area;
      if (!facts[s].liquid.empty()) {
        zf[z].liquidArea += facts[s].area;
        zf[z].liquids[facts[s].liquid] += facts[s].area;
      }
      if (!facts[s].step) zf[z].stairway = false;
      if (!motions[s].lift) zf[z].lift = false;
      if (!motions[s].door) zf[z].door = false;
    }
    zone.light = static_cast<int>(std::lround(lightSum / weight));
    zone.floorHeight = floorSum / weight;
    zone.centre = centreSum / weight;
    zone.outdoor = zf[z].skyArea > 0.5 * zone.area;
    if (zone.sectors.size() < 2) zf[z].stairway = false;
    mapLo = {std::min(mapLo.x, zone.boundsMin.x), std::min(mapLo.y, zone.boundsMin.y)};
    mapHi = {std::max(mapHi.x, zone.boundsMax.x), std::max(mapHi.y, zone.boundsMax.y)};
  }

  // What lies in each zone.
  const Spatial spatial(map);
  for (const Thing& thing : map.things) {
    const int z = zones.zoneAt(spatial, {thing.x, thing.y});
    if (z == kNoIndex) continue;
    const ThingKind* kind = thingKind(thing.type);
    if (!kind) continue;
    if (kind->thingClass == ThingClass::kKey) {
      ++zf[z].keys;
      zf[z].key = kind->key;
    }
    if (thing.type == doomednum::kPlayer1Start) zf[z].start = true;
    if (kind->thingClass == ThingClass::kMonster) ++zf[z].monsters;
    const int rank =
        kind->thingClass == ThingClass::kWeapon                                               ? 4
        : kind->thingClass == ThingClass::kPowerup                                            ? 3
        : kind->thingClass == ThingClass::kArmor && kind->doomednum != doomednum::kArmorBonus ? 2
        : thing.type == doomednum::kSoulsphere || thing.type == doomednum::kMegasphere        ? 3
                                                                                              : 0;
    if (rank > zf[z].treasureRank) {
      zf[z].treasureRank = rank;
      zf[z].treasure = kind->thingClass == ThingClass::kArmor ? "armor" : std::string(kind->name);
    }
  }
  for (const Linedef& line : map.linedefs) {
    const bool exit = lineActs(line.special, LineAction::kExit);
    // Monsters' teleporters too: they lead somewhere.
    const bool teleporter = lineActs(line.special, LineAction::kTeleport) ||
                            lineActs(line.special, LineAction::kMonsterTeleport);
    if (!exit && !teleporter) continue;
    const int z = zones.zoneOfSector[map.frontSector(line)];
    if (exit) zf[z].exit = true;
    if (teleporter) zf[z].teleporter = true;
  }

  // Passages.
  std::map<std::pair<int, int>, Passage> passages;
  std::map<std::pair<int, int>, std::pair<glm::dvec2, double>> passageMiddles;
  for (size_t li = 0; li < map.linedefs.size(); ++li) {
    const Linedef& line = map.linedefs[li];
    const int f = map.frontSector(line), b = map.backSector(line);
    if (f == kNoIndex || b == kNoIndex || f == b) continue;
    const int za = zones.zoneOfSector[f], zb = zones.zoneOfSector[b];
    if (za == zb || (line.flags & kLineBlocking)) continue;
    const auto adj = adjacent.find({std::min(f, b), std::max(f, b)});
    if (adj == adjacent.end() || adj->second.opening < kMinPassage) continue;
    PassageKind kind = PassageKind::kOpening;
    KeyColor key = KeyColor::kNone;
    if (motions[f].door || motions[b].door) {
      kind = PassageKind::kDoor;
      key = motions[f].door && motions[f].key != KeyColor::kNone ? motions[f].key : motions[b].key;
    } else if (motions[f].lift || motions[b].lift) {
      kind = PassageKind::kLift;
    } else if (zf[za].stairway || zf[zb].stairway) {
      kind = PassageKind::kStairs;
    } else if (map.sectors[f].skyCeiling() != map.sectors[b].skyCeiling()) {
      kind = PassageKind::kOutdoor;
    }
    const std::pair<int, int> pair{std::min(za, zb), std::max(za, zb)};
    Passage& p = passages[pair];
    if (p.linedefs.empty()) {
      p.zoneA = pair.first;
      p.zoneB = pair.second;
      p.kind = kind;
    } else if (priority(kind) > priority(p.kind)) {
      p.kind = kind;
    }
    if (key != KeyColor::kNone) p.key = key;
    p.linedefs.push_back(static_cast<int>(li));
    const Vertex& va = map.vertexes[line.v1];
    const Vertex& vb = map.vertexes[line.v2];
    const double length = std::hypot(vb.x - va.x, vb.y - va.y);
    auto& [sum, total] = passageMiddles[pair];
    sum += glm::dvec2{(va.x + vb.x) / 2, (va.y + vb.y) / 2} * length;
    total += length;
  }
  for (auto& [pair, passage] : passages) {
    const auto& [sum, total] = passageMiddles[pair];
    if (total > 0) passage.centre = sum / total;
    zones.passages.push_back(std::move(passage));
  }

  // Names: what the zone is, then what lies in it, then its shape, size and light.
  static const std::map<std::string, std::string> kLiquidNames = {{"nukage", "the nukage pool"},
                                                                  {"water", "the pool"},
                                                                  {"lava", "the lava pit"},
                                                                  {"blood", "the blood pool"},
                                                                  {"slime", "the slime pit"}};
  static const char* kKeyNames[] = {"", "blue", "yellow", "red"};
  for (Zone& zone : zones.zones) {
    const ZoneFacts& f = zf[&zone - zones.zones.data()];
    const double width = zone.boundsMax.x - zone.boundsMin.x,
                 depth = zone.boundsMax.y - zone.boundsMin.y;
    const double aspect = std::max(width, depth) / std::max(1.0, std::min(width, depth));
    const double fill = zone.area / std::max(1.0, width * depth);
    const bool dark = zone.light <= 112;
    std::string name;
    if (f.lift) {
      name = "the lift";
    } else if (f.door) {
      name = "the doorway";
    } else if (f.stairway) {
      name = zone.outdoor ? "the outdoor stairs" : dark ? "the dark stairway" : "the stairway";
    } else if (f.liquidArea > 0.5 * zone.area) {
      const auto most =
          std::max_element(f.liquids.begin(), f.liquids.end(),
                           [](const auto& a, const auto& b) { return a.second < b.second; });
      name = kLiquidNames.at(most->first);
    } else if (f.keys > 0) {
      name = std::string("the ") + kKeyNames[static_cast<int>(f.key)] + " key room";
    } else if (f.exit) {
      name = "the exit room";
    } else if (f.teleporter) {
      name = "the teleporter room";
    } else if (f.start) {
      name = zone.outdoor ? "the starting yard" : "the starting room";
    } else if (zone.outdoor) {
      name = zone.area >= 200000 ? "the courtyard" : "the yard";
    } else {
      std::string noun = (aspect >= 3.5 || (fill < 0.35 && std::min(width, depth) < 256))
                             ? "corridor"
                         : zone.area >= 250000 ? "hall"
                         : zone.area < 12000   ? "alcove"
                                               : "room";
      if (f.monsters >= 6 && noun != "corridor") noun = "lair";
      if (!f.treasure.empty() && noun != "corridor")
        name = "the " + f.treasure + " " + noun;
      else
        name = std::string("the ") + (dark ? "dark " : "") + noun;
    }
    zone.name = name;
  }
  // Unique names: qualify duplicates by compass direction, then height, then number.
  const glm::dvec2 mapCentre = (mapLo + mapHi) * 0.5;
  const double mapSize = std::hypot(mapHi.x - mapLo.x, mapHi.y - mapLo.y);
  const auto duplicates = [&]() {
    std::map<std::string, std::vector<int>> byName;
    for (size_t z = 0; z < zones.zones.size(); ++z)
      byName[zones.zones[z].name].push_back(static_cast<int>(z));
    std::vector<std::vector<int>> groups;
    for (auto& [name, members] : byName)
      if (members.size() > 1) groups.push_back(members);
    return groups;
  };
  for (const auto& group : duplicates())
    for (int z : group)
      zones.zones[z].name =
          qualify(zones.zones[z].name, compass(zones.zones[z].centre, mapCentre, mapSize));
  for (auto group : duplicates()) {
    if (group.size() != 2 || zones.zones[group[0]].floorHeight == zones.zones[group[1]].floorHeight)
      continue;
    if (zones.zones[group[0]].floorHeight > zones.zones[group[1]].floorHeight)
      std::swap(group[0], group[1]);
    zones.zones[group[0]].name = qualify(zones.zones[group[0]].name, "lower");
    zones.zones[group[1]].name = qualify(zones.zones[group[1]].name, "upper");
  }
  for (;;) {
    const auto groups = duplicates();
    if (groups.empty()) break;
    for (const auto& group : groups)
      for (size_t k = 1; k < group.size(); ++k)
        zones.zones[group[k]].name += " " + std::to_string(k + 1);
  }
  return zones;
}

}  // namespace gamecomic::world
