// The navigation graph: a grid of standing points linked where a walker can go between them.
#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <queue>

#include "world/line_specials.h"
#include "world/spatial.h"

namespace gamecomic::world {

namespace {

struct Walk {
  bool possible = false;
  bool drop = false;
};

// Walking through clearances sampled along a segment (no further apart than the body's
// radius, so no wall slips between two): no wall, each floor no more than a step above the
// last, room for the body's height. The body's z is the highest floor under it, as in Doom.
Walk walkThrough(const std::vector<Spatial::Clearance>& samples, bool reverse, double startZ,
                 const Body& body) {
  Walk walk{true, false};
  double z = startZ;
  for (size_t k = 0; k < samples.size(); ++k) {
    const Spatial::Clearance& c = samples[reverse ? samples.size() - 1 - k : k];
    if (c.blocked) return {};
    if (c.span.floor - z > body.maxStep || c.span.ceiling - std::max(c.span.floor, z) < body.height)
      return {};
    if (z - c.span.floor > body.maxStep) walk.drop = true;
    z = c.span.floor;
  }
  return walk;
}

// The most grid points the graph is laid on: a million, where Freedoom's largest maps need under
// 40,000 (32 units apart).
constexpr size_t kMaxNavPoints = 1'000'000;

constexpr double kNudges[][2] = {{0, 0},  {8, 0},   {-8, 0}, {0, 8},   {0, -8}, {8, 8},  {-8, 8},
                                 {8, -8}, {-8, -8}, {14, 0}, {-14, 0}, {0, 14}, {0, -14}};

}  // namespace

NavGraph buildNavGraph(const Map& map, const std::vector<SectorMotion>& motions, double spacing,
                       const Body& body) {
  NavGraph graph;
  graph.spacing = spacing;
  // Doors open; views with moving floors lowered and raised find the links they make.
  Spatial open(map);
  for (size_t s = 0; s < motions.size(); ++s)
    if (motions[s].door) {
      const SectorHeights h = open.heights(static_cast<int>(s));
      open.setHeights(static_cast<int>(s), {h.floor, std::max(h.ceiling, motions[s].openCeiling)});
    }
  Spatial lowered = open;
  for (size_t s = 0; s < motions.size(); ++s)
    if (motions[s].lift) {
      const SectorHeights h = lowered.heights(static_cast<int>(s));
      lowered.setHeights(static_cast<int>(s), {motions[s].lowFloor, h.ceiling});
    }
  Spatial raised = open;
  for (size_t s = 0; s < motions.size(); ++s)
    if (motions[s].lift) {
      const SectorHeights h = raised.heights(static_cast<int>(s));
      raised.setHeights(static_cast<int>(s),
                        {std::min(motions[s].highFloor, h.ceiling), h.ceiling});
    }

  if (map.vertexes.empty()) return graph;
  glm::dvec2 lo{1e9, 1e9}, hi{-1e9, -1e9};
  for (const Vertex& v : map.vertexes) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
  }
  // Off the round coordinates map lines lie on, so that no node sits exactly on a line.
  const double shift = spacing / 2 + 0.25;
  graph.origin = {std::floor(lo.x / spacing) * spacing + shift,
                  std::floor(lo.y / spacing) * spacing + shift};
  graph.columns = static_cast<int>((hi.x - graph.origin.x) / spacing) + 1;
  graph.rows = static_cast<int>((hi.y - graph.origin.y) / spacing) + 1;
  // Only the grid points within some sector's bounds are tried, so that the cost follows what
  // the map holds, not how far apart its outermost vertices lie.
  std::vector<glm::dvec2> sectorLo(map.sectors.size(), glm::dvec2(1e9)),
      sectorHi(map.sectors.size(), glm::dvec2(-1e9));
  for (const Linedef& line : map.linedefs) {
    for (const int sector : {map.frontSector(line), map.backSector(line)}) {
      if (sector == kNoIndex) continue;
      for (const int v : {line.v1, line.v2}) {
        const Vertex& vertex = map.vertexes[static_cast<size_t>(v)];
        auto& low = sectorLo[static_cast<size_t>(sector)];
        auto& high = sectorHi[static_cast<size_t>(sector)];
        low = {std::min(low.x, vertex.x), std::min(low.y, vertex.y)};
        high = {std::max(high.x, vertex.x), std::max(high.y, vertex.y)};
      }
    }
  }
  const size_t points = static_cast<size_t>(graph.columns) * static_cast<size_t>(graph.rows);
  std::vector<bool> tried(points, false);
  size_t candidates = 0;
  for (size_t s = 0; s < map.sectors.size(); ++s) {
    if (sectorLo[s].x > sectorHi[s].x) continue;
    const int i0 =
        std::max(0, static_cast<int>(std::floor((sectorLo[s].x - graph.origin.x) / spacing)));
    const int i1 = std::min(
        graph.columns - 1, static_cast<int>(std::ceil((sectorHi[s].x - graph.origin.x) / spacing)));
    const int j0 =
        std::max(0, static_cast<int>(std::floor((sectorLo[s].y - graph.origin.y) / spacing)));
    const int j1 = std::min(
        graph.rows - 1, static_cast<int>(std::ceil((sectorHi[s].y - graph.origin.y) / spacing)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const size_t at = static_cast<size_t>(j) * static_cast<size_t>(graph.columns) + i;
        if (!tried[at]) ++candidates;
        tried[at] = true;
      }
    if (candidates > kMaxNavPoints) {
      throw InputError({map.name, 0},
                       "its sectors span more than " + std::to_string(kMaxNavPoints) +
                           " points of a " + std::to_string(static_cast<int>(spacing)) +
                           "-unit grid, more ground than the simulator's bots can find their way "
                           "over (Freedoom's largest maps need under 40,000)");
    }
  }
  graph.nodeAtGridPoint.assign(points, kNoIndex);
  for (int j = 0; j < graph.rows; ++j)
    for (int i = 0; i < graph.columns; ++i) {
      if (!tried[static_cast<size_t>(j) * static_cast<size_t>(graph.columns) + i]) continue;
      // The grid point, or where it does not fit, a point near it that does (narrow
      // corridors between grid lines).
      const glm::dvec2 gridPoint = graph.origin + glm::dvec2(i * spacing, j * spacing);
      for (const auto& offset : kNudges) {
        const glm::dvec2 p = gridPoint + glm::dvec2(offset[0], offset[1]) * (spacing / 32);
        const Spatial::Clearance c = open.clearance(p, body);
        if (c.blocked || c.span.ceiling - c.span.floor < body.height) continue;
        graph.nodeAtGridPoint[static_cast<size_t>(j) * graph.columns + i] =
            static_cast<int>(graph.nodes.size());
        graph.nodes.push_back({{p.x, p.y, c.span.floor}, c.sector});
        break;
      }
    }

  std::vector<std::vector<NavEdge>> out(graph.nodes.size());
  const auto linkThrough = [&](const std::vector<Spatial::Crossing>& crossings, int a, int b,
                               NavEdge& edge) {
    // The most telling sector on the way: a door, else a lift.
    std::vector<int> sectors = {graph.nodes[a].sector, graph.nodes[b].sector};
    for (const auto& c : crossings) {
      sectors.push_back(map.frontSector(map.linedefs[c.linedef]));
      sectors.push_back(map.backSector(map.linedefs[c.linedef]));
    }
    for (int s : sectors)
      if (s != kNoIndex && motions[s].door) {
        edge.link = NavLink::kDoor;
        edge.sector = s;
        edge.key = motions[s].key;
        return;
      }
    for (int s : sectors)
      if (s != kNoIndex && motions[s].lift) {
        edge.link = NavLink::kLift;
        edge.sector = s;
        return;
      }
  };
  // Links a and b both ways where a walker can go.
  const auto linkPair = [&](int a, int b) {
    const glm::dvec3 pa = graph.nodes[a].position, pb = graph.nodes[b].position;
    const auto crossings = open.crossings({pa.x, pa.y}, {pb.x, pb.y});
    const float length = static_cast<float>(std::hypot(pb.x - pa.x, pb.y - pa.y));
    // Samples from just after a to b inclusive.
    const int sampleCount =
        std::max(1, static_cast<int>(std::ceil(length / std::max(body.radius, 1.0))));
    const auto sampleAlong = [&](const Spatial& spatial) {
      std::vector<Spatial::Clearance> samples;
      for (int k = 1; k <= sampleCount; ++k) {
        const double t = static_cast<double>(k) / sampleCount;
        samples.push_back(
            spatial.clearance({pa.x + (pb.x - pa.x) * t, pa.y + (pb.y - pa.y) * t}, body));
      }
      return samples;
    };
    const auto samples = sampleAlong(open);
    std::vector<Spatial::Clearance> moverSamples[2];  // floors lowered, raised
    bool nearLift = false;
    for (int s : {graph.nodes[a].sector, graph.nodes[b].sector})
      nearLift = nearLift || motions[s].lift;
    for (const auto& c : crossings)
      for (int s :
           {map.frontSector(map.linedefs[c.linedef]), map.backSector(map.linedefs[c.linedef])})
        nearLift = nearLift || (s != kNoIndex && motions[s].lift);
    for (const bool reverse : {false, true}) {
      const int from = reverse ? b : a, to = reverse ? a : b;
      // Reversed, the samples run from b to just after a: start one further, end on a.
      std::vector<Spatial::Clearance> path = samples;
      if (reverse) {
        path.pop_back();
        path.insert(path.begin(), open.clearance({pa.x, pa.y}, body));
      }
      Walk walk = walkThrough(path, reverse, graph.nodes[from].position.z, body);
      bool byLift = false;
      for (int view = 0; view < 2 && !walk.possible && nearLift; ++view) {
        // Stepping onto a lowered lift or off it at the bottom, or over a raised floor.
        const Spatial& moved = view == 0 ? lowered : raised;
        auto& movedSamples = moverSamples[view];
        if (movedSamples.empty()) {
          movedSamples = sampleAlong(moved);
          movedSamples.insert(movedSamples.begin(), moved.clearance({pa.x, pa.y}, body));
        }
        std::vector<Spatial::Clearance> liftPath(movedSamples.begin() + (reverse ? 0 : 1),
                                                 movedSamples.end() - (reverse ? 1 : 0));
        const double startZ =
            reverse ? movedSamples.back().span.floor : movedSamples.front().span.floor;
        walk = walkThrough(liftPath, reverse, startZ, body);
        byLift = walk.possible;
      }
      if (!walk.possible) continue;
      NavEdge edge;
      edge.to = to;
      edge.length = length;
      edge.link = walk.drop ? NavLink::kDrop : NavLink::kWalk;
      linkThrough(crossings, from, to, edge);
      if (byLift && edge.link != NavLink::kLift) continue;  // the lift must be on the way
      out[from].push_back(edge);
    }
  };
  constexpr int kForward[4][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}};
  for (int j = 0; j < graph.rows; ++j)
    for (int i = 0; i < graph.columns; ++i) {
      const int a = graph.nodeAtGridPoint[static_cast<size_t>(j) * graph.columns + i];
      if (a == kNoIndex) continue;
      for (const auto& d : kForward) {
        const int ni = i + d[0], nj = j + d[1];
        if (ni < 0 || ni >= graph.columns || nj >= graph.rows) continue;
        const int b = graph.nodeAtGridPoint[static_cast<size_t>(nj) * graph.columns + ni];
        if (b != kNoIndex) linkPair(a, b);
      }
    }
  std::vector<std::pair<int, int>> destinations;  // teleport destination node, its sector
  // Starts and pick-ups get nodes of their own, linked to the grid points around them, so
  // a start in a niche narrower than the grid is still on the graph.
  for (const Thing& thing : map.things) {
    const ThingKind* kind = thingKind(thing.type);
    if (!kind || kind->thingClass == ThingClass::kMonster ||
        kind->thingClass == ThingClass::kDecoration)
      continue;
    const glm::dvec2 p{thing.x, thing.y};
    const int sector = open.sectorAt(p);
    if (sector == kNoIndex) continue;
    const double floor = open.spanUnder(p, body.radius).floor;
    if (!open.fits({p.x, p.y, floor}, body)) continue;
    const int node = static_cast<int>(graph.nodes.size());
    graph.nodes.push_back({{p.x, p.y, floor}, sector});
    graph.thingNodes.push_back(node);
    if (kind->thingClass == ThingClass::kTeleportDestination)
      destinations.push_back({node, sector});
    out.emplace_back();
    const int ci = static_cast<int>(std::floor((p.x - graph.origin.x) / spacing));
    const int cj = static_cast<int>(std::floor((p.y - graph.origin.y) / spacing));
    for (int j = cj - 1; j <= cj + 2; ++j)
      for (int i = ci - 1; i <= ci + 2; ++i) {
        if (i < 0 || j < 0 || i >= graph.columns || j >= graph.rows) continue;
        const int other = graph.nodeAtGridPoint[static_cast<size_t>(j) * graph.columns + i];
        if (other != kNoIndex) linkPair(other, node);
      }
    for (size_t k = 0; k + 1 < graph.thingNodes.size(); ++k) {
      const int other = graph.thingNodes[k];
      const glm::dvec3 q = graph.nodes[other].position;
      if (std::hypot(q.x - p.x, q.y - p.y) <= 2 * spacing) linkPair(other, node);
    }
  }
  // Teleporter lines (not the monsters-only ones) take a walker on their front side to the
  // destination thing in a sector with the line's tag.
  for (size_t li = 0; li < map.linedefs.size(); ++li) {
    const Linedef& line = map.linedefs[li];
    if (!lineActs(line.special, LineAction::kTeleport)) continue;
    int destination = kNoIndex;
    for (const auto& [node, sector] : destinations)
      if (map.sectors[sector].tag == line.tag && line.tag != 0) destination = node;
    if (destination == kNoIndex) continue;
    const glm::dvec2 a{map.vertexes[line.v1].x, map.vertexes[line.v1].y};
    const glm::dvec2 b{map.vertexes[line.v2].x, map.vertexes[line.v2].y};
    const glm::dvec2 ab = b - a;
    const double length2 = ab.x * ab.x + ab.y * ab.y;
    if (length2 <= 0) continue;
    const glm::dvec2 lo = glm::min(a, b) - glm::dvec2(spacing),
                     hi = glm::max(a, b) + glm::dvec2(spacing);
    for (int j = static_cast<int>(std::floor((lo.y - graph.origin.y) / spacing));
         j <= static_cast<int>(std::ceil((hi.y - graph.origin.y) / spacing)); ++j)
      for (int i = static_cast<int>(std::floor((lo.x - graph.origin.x) / spacing));
           i <= static_cast<int>(std::ceil((hi.x - graph.origin.x) / spacing)); ++i) {
        if (i < 0 || j < 0 || i >= graph.columns || j >= graph.rows) continue;
        const int node = graph.nodeAtGridPoint[static_cast<size_t>(j) * graph.columns + i];
        if (node == kNoIndex) continue;
        const glm::dvec2 p{graph.nodes[node].position.x, graph.nodes[node].position.y};
        const double t = std::clamp(((p.x - a.x) * ab.x + (p.y - a.y) * ab.y) / length2, 0.0, 1.0);
        const glm::dvec2 nearest = a + ab * t;
        const double distance = std::hypot(p.x - nearest.x, p.y - nearest.y);
        const bool front = ab.x * (p.y - a.y) - ab.y * (p.x - a.x) < 0;
        if (!front || distance > spacing) continue;
        NavEdge edge;
        edge.to = destination;
        edge.link = NavLink::kTeleport;
        edge.length = static_cast<float>(distance);
        edge.linedef = static_cast<int>(li);
        out[node].push_back(edge);
      }
  }

  graph.firstEdge.reserve(graph.nodes.size() + 1);
  for (auto& edges : out) {
    graph.firstEdge.push_back(static_cast<uint32_t>(graph.edges.size()));
    graph.edges.insert(graph.edges.end(), edges.begin(), edges.end());
  }
  graph.firstEdge.push_back(static_cast<uint32_t>(graph.edges.size()));
  return graph;
}

int NavGraph::nearestNode(const Spatial& spatial, glm::dvec3 feet) const {
  if (columns == 0) return kNoIndex;
  const int ci = static_cast<int>(std::round((feet.x - origin.x) / spacing));
  const int cj = static_cast<int>(std::round((feet.y - origin.y) / spacing));
  int best = kNoIndex;
  double bestDistance = 1e30;
  for (int j = cj - 2; j <= cj + 2; ++j)
    for (int i = ci - 2; i <= ci + 2; ++i) {
      if (i < 0 || j < 0 || i >= columns || j >= rows) continue;
      const int n = nodeAtGridPoint[static_cast<size_t>(j) * columns + i];
      if (n == kNoIndex) continue;
      const glm::dvec3 p = nodes[n].position;
      const double distance = std::hypot(p.x - feet.x, p.y - feet.y);
      if (distance >= bestDistance || distance > 2 * spacing) continue;
      if (!spatial.lineOfSight({feet.x, feet.y, feet.z + kMaxStep + 1},
                               {p.x, p.y, p.z + kMaxStep + 1}))
        continue;
      best = n;
      bestDistance = distance;
    }
  for (int n : thingNodes) {
    const glm::dvec3 p = nodes[n].position;
    const double distance = std::hypot(p.x - feet.x, p.y - feet.y);
    if (distance >= bestDistance || distance > 2 * spacing) continue;
    if (!spatial.lineOfSight({feet.x, feet.y, feet.z + kMaxStep + 1},
                             {p.x, p.y, p.z + kMaxStep + 1}))
      continue;
    best = n;
    bestDistance = distance;
  }
  return best;
}

int NavGraph::reachableCount(int from, int limit) const {
  if (from < 0 || from >= static_cast<int>(nodes.size())) return 0;
  std::vector<char> seen(nodes.size(), 0);
  std::vector<int> queue{from};
  seen[static_cast<size_t>(from)] = 1;
  for (size_t head = 0; head < queue.size() && static_cast<int>(queue.size()) < limit; ++head) {
    for (uint32_t e = firstEdge[queue[head]]; e < firstEdge[queue[head] + 1]; ++e) {
      const int to = edges[e].to;
      if (seen[static_cast<size_t>(to)]) continue;
      seen[static_cast<size_t>(to)] = 1;
      queue.push_back(to);
    }
  }
  return std::min(static_cast<int>(queue.size()), limit);
}

std::vector<int> NavGraph::path(int from, int to) const {
  const size_t n = nodes.size();
  if (from < 0 || to < 0 || static_cast<size_t>(from) >= n || static_cast<size_t>(to) >= n)
    return {};
  std::vector<float> cost(n, 1e30f);
  std::vector<int> previous(n, kNoIndex);
  const auto heuristic = [&](int a) {
    return static_cast<float>(std::hypot(nodes[a].position.x - nodes[to].position.x,
                                         nodes[a].position.y - nodes[to].position.y));
  };
  using Entry = std::pair<float, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[from] = 0;
  open.push({heuristic(from), from});
  while (!open.empty()) {
    const auto [estimate, at] = open.top();
    open.pop();
    if (at == to) break;
    if (estimate > cost[at] + heuristic(at) + 1e-3f) continue;
    for (uint32_t e = firstEdge[at]; e < firstEdge[at + 1]; ++e) {
      const NavEdge& edge = edges[e];
      const float next = cost[at] + edge.length;
      if (next >= cost[edge.to]) continue;
      cost[edge.to] = next;
      previous[edge.to] = at;
      open.push({next + heuristic(edge.to), edge.to});
    }
  }
  if (from != to && previous[to] == kNoIndex) return {};
  std::vector<int> route;
  for (int at = to; at != kNoIndex; at = previous[at]) route.push_back(at);
  std::reverse(route.begin(), route.end());
  return route;
}

}  // namespace gamecomic::world
