// Spatial queries on a grid of lines: point location by ray casting, line of sight, and
// Doom-style collision of a circle against lines and steps.
#include "world/spatial.h"

#include <algorithm>
#include <cmath>

#include "world/line_specials.h"

namespace gamecomic::world {

namespace {

constexpr double kCell = 128;

double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

double distanceToSegment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 ab = b - a;
  const double length2 = ab.x * ab.x + ab.y * ab.y;
  double t = length2 > 0 ? ((p.x - a.x) * ab.x + (p.y - a.y) * ab.y) / length2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  const glm::dvec2 d = p - (a + ab * t);
  return std::sqrt(d.x * d.x + d.y * d.y);
}

// Where segment p->p+r meets segment q->q+s: t along the first, u along the second.
bool segmentsMeet(glm::dvec2 p, glm::dvec2 r, glm::dvec2 q, glm::dvec2 s, double& t, double& u) {
  const double denominator = cross(r, s);
  if (std::abs(denominator) < 1e-12) return false;
  t = cross(q - p, s) / denominator;
  u = cross(q - p, r) / denominator;
  return t >= 0 && t <= 1 && u >= 0 && u <= 1;
}

}  // namespace

std::vector<SectorMotion> sectorMotions(const Map& map) {
  std::vector<SectorMotion> motions(map.sectors.size());
  std::vector<std::vector<int>> neighbours(map.sectors.size());
  std::vector<std::vector<int>> byTag;
  for (size_t s = 0; s < map.sectors.size(); ++s) {
    const int tag = map.sectors[s].tag;
    if (tag <= 0) continue;
    if (byTag.size() <= static_cast<size_t>(tag)) byTag.resize(tag + 1);
    byTag[tag].push_back(static_cast<int>(s));
  }
  const auto tagged = [&](int tag) -> const std::vector<int>& {
    static const std::vector<int> none;
    return tag > 0 && static_cast<size_t>(tag) < byTag.size() ? byTag[tag] : none;
  };
  for (const Linedef& line : map.linedefs) {
    const int front = map.frontSector(line), back = map.backSector(line);
    if (front != kNoIndex && back != kNoIndex && front != back) {
      neighbours[front].push_back(back);
      neighbours[back].push_back(front);
    }
    const LineSpecial* special = lineSpecial(line.special);
    if (!special) continue;
    // A door used by hand opens the sector behind it; the others act on the tagged sectors.
    if (special->action == LineAction::kDoorBehind && back != kNoIndex) {
      motions[back].door = true;
      if (special->key != KeyColor::kNone) motions[back].key = special->key;
    }
    if (special->action == LineAction::kDoorTagged) {
      for (int s : tagged(line.tag)) {
        motions[s].door = true;
        if (special->key != KeyColor::kNone) motions[s].key = special->key;
      }
    }
    // Floors that lower or rise count as lifts: they go down to let a walker on or off.
    if (special->action == LineAction::kLift || special->action == LineAction::kLowerFloor ||
        special->action == LineAction::kRaiseFloor) {
      for (int s : tagged(line.tag)) motions[s].lift = true;
    }
  }
  for (size_t s = 0; s < map.sectors.size(); ++s) {
    const Sector& sector = map.sectors[s];
    double lowestCeiling = 32767, lowestFloor = sector.floorHeight, nextFloor = 32767;
    for (int n : neighbours[s]) {
      const Sector& other = map.sectors[n];
      lowestCeiling = std::min<double>(lowestCeiling, other.ceilingHeight);
      lowestFloor = std::min<double>(lowestFloor, other.floorHeight);
      if (other.floorHeight > sector.floorHeight)
        nextFloor = std::min<double>(nextFloor, other.floorHeight);
    }
    motions[s].openCeiling = neighbours[s].empty() ? sector.ceilingHeight : lowestCeiling - 4;
    motions[s].lowFloor = lowestFloor;
    motions[s].highFloor = nextFloor == 32767 ? sector.floorHeight : nextFloor;
  }
  return motions;
}

Spatial::Spatial(const Map& map) {
  heights_.reserve(map.sectors.size());
  for (const Sector& s : map.sectors)
    heights_.push_back({double(s.floorHeight), double(s.ceilingHeight)});
  glm::dvec2 lo{1e9, 1e9}, hi{-1e9, -1e9};
  for (const Vertex& v : map.vertexes) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
  }
  if (map.vertexes.empty()) lo = hi = {0, 0};
  origin_ = lo - glm::dvec2(kCell, kCell);
  columns_ = static_cast<int>((hi.x - origin_.x) / kCell) + 2;
  rows_ = static_cast<int>((hi.y - origin_.y) / kCell) + 2;
  cells_.assign(static_cast<size_t>(columns_) * rows_, {});
  lines_.reserve(map.linedefs.size());
  for (size_t i = 0; i < map.linedefs.size(); ++i) {
    const Linedef& l = map.linedefs[i];
    Line line;
    line.a = {map.vertexes[l.v1].x, map.vertexes[l.v1].y};
    line.b = {map.vertexes[l.v2].x, map.vertexes[l.v2].y};
    line.front = map.frontSector(l);
    line.back = map.backSector(l);
    line.flags = l.flags;
    const int x0 = static_cast<int>((std::min(line.a.x, line.b.x) - origin_.x) / kCell);
    const int x1 = static_cast<int>((std::max(line.a.x, line.b.x) - origin_.x) / kCell);
    const int y0 = static_cast<int>((std::min(line.a.y, line.b.y) - origin_.y) / kCell);
    const int y1 = static_cast<int>((std::max(line.a.y, line.b.y) - origin_.y) / kCell);
    line.cellX0 = x0;
    line.cellY0 = y0;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        cells_[static_cast<size_t>(y) * columns_ + x].push_back(static_cast<int>(i));
    lines_.push_back(line);
  }
}

template <typename Visit>
void Spatial::forLinesNear(glm::dvec2 lo, glm::dvec2 hi, Visit&& visit) const {
  const int x0 =
      std::clamp(static_cast<int>(std::floor((lo.x - origin_.x) / kCell)), 0, columns_ - 1);
  const int x1 =
      std::clamp(static_cast<int>(std::floor((hi.x - origin_.x) / kCell)), 0, columns_ - 1);
  const int y0 = std::clamp(static_cast<int>(std::floor((lo.y - origin_.y) / kCell)), 0, rows_ - 1);
  const int y1 = std::clamp(static_cast<int>(std::floor((hi.y - origin_.y) / kCell)), 0, rows_ - 1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      for (int index : cells_[static_cast<size_t>(y) * columns_ + x]) {
        const Line& line = lines_[index];
        // Visit each line once: in the first cell of the query its bounding box shares.
        if (std::max(line.cellX0, x0) != x || std::max(line.cellY0, y0) != y) continue;
        if (!visit(index, line)) return;
      }
}

template <typename Visit>
void Spatial::forLinesAlong(glm::dvec2 from, glm::dvec2 to, Visit&& visit) const {
  // Cells the segment passes through (Amanatides and Woo); a line may be visited twice.
  const glm::dvec2 a = (from - origin_) / kCell, b = (to - origin_) / kCell;
  int x = static_cast<int>(std::floor(a.x)), y = static_cast<int>(std::floor(a.y));
  const int endX = static_cast<int>(std::floor(b.x)), endY = static_cast<int>(std::floor(b.y));
  const glm::dvec2 d = b - a;
  const int stepX = d.x > 0 ? 1 : -1, stepY = d.y > 0 ? 1 : -1;
  const double deltaX = d.x != 0 ? std::abs(1 / d.x) : 1e30,
               deltaY = d.y != 0 ? std::abs(1 / d.y) : 1e30;
  double nextX = d.x != 0 ? ((stepX > 0 ? x + 1 - a.x : a.x - x) * deltaX) : 1e30;
  double nextY = d.y != 0 ? ((stepY > 0 ? y + 1 - a.y : a.y - y) * deltaY) : 1e30;
  for (int guard = 0; guard < 4 * (columns_ + rows_) + 4; ++guard) {
    if (x >= 0 && y >= 0 && x < columns_ && y < rows_)
      for (int index : cells_[static_cast<size_t>(y) * columns_ + x])
        if (!visit(index, lines_[index])) return;
    if (x == endX && y == endY) return;
    if (nextX < nextY) {
      if (nextX > 1) return;
      nextX += deltaX;
      x += stepX;
    } else {
      if (nextY > 1) return;
      nextY += deltaY;
      y += stepY;
    }
  }
}

int Spatial::sectorAt(glm::dvec2 p) const {
  if (columns_ == 0) return kNoIndex;
  const int row = static_cast<int>(std::floor((p.y - origin_.y) / kCell));
  int column = static_cast<int>(std::floor((p.x - origin_.x) / kCell));
  if (row < 0 || row >= rows_ || column >= columns_) return kNoIndex;
  column = std::max(column, 0);
  // Cast a ray east; the nearest line it crosses tells which side p is on.
  double bestX = 1e30;
  int best = kNoIndex;
  for (int x = column; x < columns_; ++x) {
    for (int index : cells_[static_cast<size_t>(row) * columns_ + x]) {
      const Line& line = lines_[index];
      if ((line.a.y > p.y) == (line.b.y > p.y)) continue;
      const double crossX =
          line.a.x + (p.y - line.a.y) * (line.b.x - line.a.x) / (line.b.y - line.a.y);
      if (crossX < p.x || crossX >= bestX) continue;
      bestX = crossX;
      // Going north, the line has p (west of it) on its left, the back.
      best = line.b.y > line.a.y ? line.back : line.front;
    }
    if (bestX < origin_.x + (x + 1) * kCell) break;
  }
  return best;
}

std::optional<double> Spatial::floorAt(glm::dvec2 point) const {
  const int sector = sectorAt(point);
  if (sector == kNoIndex) return std::nullopt;
  return heights_[sector].floor;
}

std::optional<double> Spatial::ceilingAt(glm::dvec2 point) const {
  const int sector = sectorAt(point);
  if (sector == kNoIndex) return std::nullopt;
  return heights_[sector].ceiling;
}

bool Spatial::lineOfSight(glm::dvec3 from, glm::dvec3 to) const {
  const glm::dvec2 p{from.x, from.y}, r = glm::dvec2{to.x, to.y} - p;
  bool clear = true;
  forLinesAlong(p, {to.x, to.y}, [&](int, const Line& line) {
    double t, u;
    if (!segmentsMeet(p, r, line.a, line.b - line.a, t, u)) return true;
    if (line.back == kNoIndex) return clear = false;
    const SectorHeights& f = heights_[line.front];
    const SectorHeights& b = heights_[line.back];
    const double z = from.z + t * (to.z - from.z);
    if (z < std::max(f.floor, b.floor) || z > std::min(f.ceiling, b.ceiling)) return clear = false;
    return true;
  });
  return clear;
}

SectorHeights Spatial::spanUnder(glm::dvec2 centre, double radius) const {
  const int sector = sectorAt(centre);
  SectorHeights span = sector == kNoIndex ? SectorHeights{0, 0} : heights_[sector];
  forLinesNear(centre - glm::dvec2(radius), centre + glm::dvec2(radius),
               [&](int, const Line& line) {
                 if (distanceToSegment(centre, line.a, line.b) >= radius) return true;
                 for (int s : {line.front, line.back}) {
                   if (s == kNoIndex) continue;
                   span.floor = std::max(span.floor, heights_[s].floor);
                   span.ceiling = std::min(span.ceiling, heights_[s].ceiling);
                 }
                 return true;
               });
  return span;
}

int Spatial::blocker(glm::dvec3 feet, const Body& body, double* floorOut) const {
  const glm::dvec2 centre{feet.x, feet.y};
  const int sector = sectorAt(centre);
  if (sector == kNoIndex) return -2;
  double floor = heights_[sector].floor, ceiling = heights_[sector].ceiling;
  int floorLine = kNoIndex, ceilingLine = kNoIndex, wall = kNoIndex;
  forLinesNear(centre - glm::dvec2(body.radius), centre + glm::dvec2(body.radius),
               [&](int index, const Line& line) {
                 if (distanceToSegment(centre, line.a, line.b) >= body.radius) return true;
                 if (line.back == kNoIndex || (line.flags & kLineBlocking) ||
                     (body.monster && (line.flags & kLineBlockMonsters))) {
                   wall = index;
                   return false;
                 }
                 for (int s : {line.front, line.back}) {
                   if (heights_[s].floor > floor) {
                     floor = heights_[s].floor;
                     floorLine = index;
                   }
                   if (heights_[s].ceiling < ceiling) {
                     ceiling = heights_[s].ceiling;
                     ceilingLine = index;
                   }
                 }
                 return true;
               });
  if (wall != kNoIndex) return wall;
  if (floorOut) *floorOut = floor;
  if (floor - feet.z > body.maxStep) return floorLine == kNoIndex ? -2 : floorLine;
  if (ceiling - floor < body.height || ceiling - feet.z < body.height)
    return ceilingLine == kNoIndex ? (floorLine == kNoIndex ? -2 : floorLine) : ceilingLine;
  return kNoIndex;
}

Spatial::Clearance Spatial::clearance(glm::dvec2 centre, const Body& body) const {
  Clearance result;
  result.sector = sectorAt(centre);
  if (result.sector == kNoIndex) return result;
  result.span = heights_[result.sector];
  result.blocked = false;
  forLinesNear(centre - glm::dvec2(body.radius), centre + glm::dvec2(body.radius),
               [&](int, const Line& line) {
                 if (distanceToSegment(centre, line.a, line.b) >= body.radius) return true;
                 if (line.back == kNoIndex || (line.flags & kLineBlocking) ||
                     (body.monster && (line.flags & kLineBlockMonsters))) {
                   result.blocked = true;
                   return false;
                 }
                 for (int s : {line.front, line.back}) {
                   result.span.floor = std::max(result.span.floor, heights_[s].floor);
                   result.span.ceiling = std::min(result.span.ceiling, heights_[s].ceiling);
                 }
                 return true;
               });
  return result;
}

bool Spatial::fits(glm::dvec3 feet, const Body& body) const {
  return blocker(feet, body, nullptr) == kNoIndex;
}

MoveResult Spatial::move(glm::dvec3 feet, glm::dvec2 delta, const Body& body) const {
  MoveResult result;
  result.position = feet;
  const double length = std::sqrt(delta.x * delta.x + delta.y * delta.y);
  const int steps = std::max(1, static_cast<int>(std::ceil(length / std::max(body.radius, 1.0))));
  const glm::dvec2 step = delta / static_cast<double>(steps);
  glm::dvec3 at = feet;
  for (int i = 0; i < steps; ++i) {
    bool moved = false;
    for (const glm::dvec2 tryStep : {step, glm::dvec2{step.x, 0}, glm::dvec2{0, step.y}}) {
      if (tryStep.x == 0 && tryStep.y == 0) continue;
      double floor = at.z;
      const glm::dvec3 next{at.x + tryStep.x, at.y + tryStep.y, at.z};
      const int line = blocker(next, body, &floor);
      if (line == kNoIndex) {
        at = {next.x, next.y, floor};
        moved = true;
        break;
      }
      if (!result.blocked) {
        result.blocked = true;
        result.blockingLine = line >= 0 ? line : kNoIndex;
      }
    }
    if (!moved) break;
  }
  result.position = at;
  return result;
}

std::vector<Spatial::Crossing> Spatial::crossings(glm::dvec2 from, glm::dvec2 to) const {
  std::vector<Crossing> found;
  const glm::dvec2 r = to - from;
  forLinesAlong(from, to, [&](int index, const Line& line) {
    double t, u;
    if (segmentsMeet(from, r, line.a, line.b - line.a, t, u))
      found.push_back({index, t, cross(line.b - line.a, r) > 0});  // heading to the left, the back
    return true;
  });
  std::sort(found.begin(), found.end(), [](const Crossing& a, const Crossing& b) {
    return a.t != b.t ? a.t < b.t : a.linedef < b.linedef;
  });
  found.erase(
      std::unique(found.begin(), found.end(),
                  [](const Crossing& a, const Crossing& b) { return a.linedef == b.linedef; }),
      found.end());
  return found;
}

}  // namespace gamecomic::world
