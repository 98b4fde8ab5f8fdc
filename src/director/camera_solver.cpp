#include "director/camera_solver.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "core/error.h"
#include "core/math.h"
#include "director/wording.h"
#include "world/map_at_tick.h"

namespace gamecomic::director {
namespace {

// Height of the centre above the feet, and of the camera above the centre, per shot.
double centreHeight(Shot shot) { return shot == Shot::kCloseUp ? 42 : 32; }
double elevationFor(Shot shot) {
  switch (shot) {
    case Shot::kCloseUp:
      return 4;
    case Shot::kMedium:
      return 14;
    case Shot::kLong:
      return 36;
    case Shot::kWide:
      return 90;
    case Shot::kFirstPerson:
      return 0;
  }
  return 14;
}
// The share of the picture the main entity should fill for its shot.
double targetShare(Shot shot) {
  switch (shot) {
    case Shot::kCloseUp:
      return 0.10;
    case Shot::kMedium:
      return 0.035;
    case Shot::kLong:
      return 0.012;
    case Shot::kWide:
      return 0.005;
    case Shot::kFirstPerson:
      return 0.01;
  }
  return 0.035;
}

// The share of the picture the main entity's box should cover once framed (CRAFT.md: a close-up
// head and shoulders, about a third of the panel or more; a medium shot the figure from the
// knees up, a sixth or more; a long shot the whole figure in its place, a twentieth or more). A
// little above those, since the layout crops the fringes. A wide shot shows the place, with
// the subject still found at a glance (a twentieth).
double boxShare(Shot shot) {
  switch (shot) {
    case Shot::kCloseUp:
      return 0.40;
    case Shot::kMedium:
      return 0.20;
    case Shot::kLong:
      return 0.08;
    case Shot::kWide:
      return 0.05;
    case Shot::kFirstPerson:
      return 0;
  }
  return 0;
}
constexpr double kFrameMargin = 0.04;  // what must be seen stays this far inside the picture
// How far a killer strikes from for its blow to be seen over its shoulder (map units).
constexpr double kFarBlow = 160;

// The main entity (an index of the session) as an id render shows it: its pixels, whether it
// touches the picture's edge, its box, counted into candidate.
void seeMain(const FrameBuffers& buffers, int main, CandidateCamera& candidate) {
  const uint32_t id = static_cast<uint32_t>(main) + 1;
  const double w = buffers.width, h = buffers.height;
  for (int y = 0; y < buffers.height; ++y) {
    for (int x = 0; x < buffers.width; ++x) {
      if (buffers.ids[static_cast<size_t>(y) * buffers.width + x] != id) continue;
      ++candidate.mainPixels;
      candidate.mainCut = candidate.mainCut || x == 0 || y == 0 || x == buffers.width - 1 ||
                          y == buffers.height - 1;
      candidate.mainBox.add(x / w, y / h, 1 / w, 1 / h);
    }
  }
}

// Where a point of the picture lands once the camera turns to aim and zooms k times.
double zoomed(double v, double aim, double k) { return 0.5 + (v - aim) * k; }

// Rounded to 1 / perUnit, so that the file shows short numbers.
double rounded(double value, double perUnit) { return std::round(value * perUnit) / perUnit + 0.0; }

glm::dvec3 feetOf(const EntityState& state) { return {state.x, state.y, state.z}; }

// Which side of the line a to b the point lies on: +1 left, -1 right, 0 on it.
int sideOf(glm::dvec2 a, glm::dvec2 b, glm::dvec2 point) {
  const glm::dvec2 line = b - a, offset = point - a;
  const double cross = line.x * offset.y - line.y * offset.x;
  return cross > 1e-6 ? 1 : cross < -1e-6 ? -1 : 0;
}

}  // namespace

SolverConfig solverConfigFor(int panelWidth, int panelHeight) {
  SolverConfig config;
  if (panelWidth > 0 && panelHeight > 0) {
    config.scoreWidth =
        std::max(1, static_cast<int>(std::lround(config.scoreHeight *
                                                 static_cast<double>(panelWidth) / panelHeight)));
  }
  return config;
}

struct CameraSolver::MapState {
  std::vector<std::pair<int, int>> heights;  // floor and ceiling of every sector
  world::Spatial spatial;
};

CameraSolver::CameraSolver(const world::World& world, const Session& session, ViewRenderer& views,
                           SolverConfig config)
    : world_(world), session_(session), views_(views), config_(config), replay_(session) {}

CameraSolver::~CameraSolver() = default;

const world::Spatial& CameraSolver::spatialAt(int tick) {
  const world::Map map = world::mapAtTick(world_, session_, tick);
  std::vector<std::pair<int, int>> heights = world::sectorHeights(map);
  if (!mapState_ || mapState_->heights != heights) {
    mapState_ = std::make_unique<MapState>();
    mapState_->heights = std::move(heights);
    mapState_->spatial = world::Spatial(map);
  }
  return mapState_->spatial;
}

double CameraSolver::distanceFor(Shot shot) const {
  switch (shot) {
    case Shot::kCloseUp:
      return config_.closeUpDistance;
    case Shot::kMedium:
      return config_.mediumDistance;
    case Shot::kLong:
      return config_.longDistance;
    case Shot::kWide:
      return config_.wideDistance;
    case Shot::kFirstPerson:
      return 0;
  }
  return config_.mediumDistance;
}

// Puts the candidate on the circle, or nearer the centre where a wall or the map's edge is in
// the way (and higher, where the centre lies below a ledge, as in a pit); false when no place on
// the ray sees the centre.
bool CameraSolver::placeCamera(const world::Spatial& spatial, glm::dvec3 centre, double angle,
                               double distance, double elevation,
                               CandidateCamera& candidate) const {
  const glm::dvec2 direction{std::cos(radians(angle)), std::sin(radians(angle))};
  std::optional<glm::dvec3> inside;  // the nearest place inside the map
  for (double d = distance; d >= config_.nearest; d -= config_.advanceStep) {
    const glm::dvec2 xy = glm::dvec2(centre) + direction * d;
    const int sector = spatial.sectorAt(xy);
    if (sector < 0) continue;
    const world::SectorHeights& heights = spatial.heights(sector);
    const double low = heights.floor + config_.headroom, high = heights.ceiling - config_.headroom;
    if (high <= low) continue;
    inside = glm::dvec3{xy.x, xy.y, std::clamp(centre.z + elevation, low, high)};
    for (double rise : {0.0, 40.0, 96.0}) {
      const glm::dvec3 eye{xy.x, xy.y, std::clamp(centre.z + elevation + rise, low, high)};
      if (spatial.lineOfSight(eye, centre)) {
        candidate.camera = lookAt(eye, centre);
        candidate.advanced = d < distance;
        return true;
      }
      if (eye.z >= high) break;
    }
  }
  if (inside) {
    candidate.camera = lookAt(*inside, centre);
    candidate.advanced = true;
    candidate.blind = true;
    return true;
  }
  const glm::dvec3 eye = centre + glm::dvec3(direction * distance, elevation);
  candidate.camera = lookAt(eye, centre);
  return false;
}

CameraSolution CameraSolver::solve(const FrameDirective& frame, SceneMemory& memory,
                                   const FileLoc& where) {
  auto entityOf = [&](const std::string& id) {
    const int entity = session_.findEntity(id);
    if (entity < 0)
      throw InputError(where, "the frame at tick " + std::to_string(frame.tick) + " names '" + id +
                                  "', which is not an entity of the session log " +
                                  session_.source);
    return entity;
  };
  const int main = frame.main.empty() ? -1 : entityOf(frame.main);
  std::vector<int> secondaries;
  for (const std::string& id : frame.secondary) secondaries.push_back(entityOf(id));

  std::vector<EntityState> state;
  replay_.stateAt(frame.tick, state);
  CameraSolution solution;
  const world::Spatial& spatial = spatialAt(frame.tick);

  Shot shot = frame.shot;
  if (shot == Shot::kFirstPerson && main >= 0) {
    const EntityState& eyes = state[static_cast<size_t>(main)];
    CandidateCamera candidate;
    candidate.camera = firstPersonCamera(feetOf(eyes), eyes.angle);
    candidate.angle = eyes.angle;
    candidate.usable = true;
    // The eyes are worth looking through only when they see someone of the frame.
    FrameBuffers buffers;
    views_.renderInto(candidate.camera, frame.tick, main, idRequest(), buffers);
    for (const uint32_t id : buffers.ids) {
      for (int entity : secondaries) {
        if (entity != main && id == static_cast<uint32_t>(entity) + 1) ++candidate.secondaryPixels;
      }
    }
    if (candidate.secondaryPixels > 0) {
      solution.candidates.push_back(candidate);
      solution.chosen = 0;
    } else {
      solution.outsideTheEyes = true;
      shot = Shot::kMedium;
    }
  }
  if (solution.chosen < 0) {
    // The centre: the main entity, a little toward its first secondary for wider shots.
    glm::dvec3 centre{0.0};
    double facing = 0;
    if (main >= 0) {
      const EntityState& s = state[static_cast<size_t>(main)];
      const bool body = session_.entities[static_cast<size_t>(main)].entityClass == "player" ||
                        session_.entities[static_cast<size_t>(main)].entityClass == "monster";
      const bool lying = body && s.health <= 0;  // a corpse lies on the floor
      centre = feetOf(s) + glm::dvec3(0, 0, lying ? 10.0 : centreHeight(shot));
      facing = s.angle;
      if (!secondaries.empty() && shot != Shot::kCloseUp) {
        const EntityState& other = state[static_cast<size_t>(secondaries.front())];
        const glm::dvec3 otherCentre = feetOf(other) + glm::dvec3(0, 0, centreHeight(shot));
        const double share = shot == Shot::kMedium ? 0.3 : 0.5;
        const glm::dvec3 between = glm::mix(centre, otherCentre, share);
        // Not into a wall between them: the centre must be in sight of the main entity.
        if (other.present && glm::distance(centre, otherCentre) < 2 * distanceFor(shot) &&
            spatial.sectorAt(glm::dvec2(between)) >= 0 && spatial.lineOfSight(centre, between))
          centre = between;
      }
    } else if (frame.point) {
      centre = {frame.point->x, frame.point->y, frame.point->z};
      // A point between entities in different rooms may be inside a wall: then the first of them.
      if (!secondaries.empty()) {
        const EntityState& first = state[static_cast<size_t>(secondaries.front())];
        const glm::dvec3 firstCentre = feetOf(first) + glm::dvec3(0, 0, centreHeight(shot));
        if (spatial.sectorAt(glm::dvec2(centre)) < 0 || !spatial.lineOfSight(firstCentre, centre))
          centre = firstCentre;
      }
    }
    // Keep the centre itself inside the map's space, so that sight lines to it mean something.
    if (const int sector = spatial.sectorAt(glm::dvec2(centre)); sector >= 0) {
      const world::SectorHeights& heights = spatial.heights(sector);
      if (heights.ceiling - heights.floor > 2)
        centre.z = std::clamp(centre.z, heights.floor + 1, heights.ceiling - 1);
    }

    // The line of action: the point of view (or the main entity) and the next one shown.
    std::vector<int> shown;
    if (main >= 0) shown.push_back(main);
    for (int entity : secondaries)
      if (std::find(shown.begin(), shown.end(), entity) == shown.end()) shown.push_back(entity);
    const int pov = session_.findEntity(memory.pov);
    int lineFrom = -1, lineTo = -1;
    if (std::find(shown.begin(), shown.end(), pov) != shown.end())
      lineFrom = pov;
    else if (!shown.empty())
      lineFrom = shown.front();
    for (int entity : shown) {
      if (entity != lineFrom && state[static_cast<size_t>(entity)].present) {
        lineTo = entity;
        break;
      }
    }
    std::string lineKey;
    glm::dvec2 lineA{0.0}, lineB{0.0};
    if (lineFrom >= 0 && lineTo >= 0) {
      lineA = glm::dvec2(feetOf(state[static_cast<size_t>(lineFrom)]));
      lineB = glm::dvec2(feetOf(state[static_cast<size_t>(lineTo)]));
      if (glm::distance(lineA, lineB) > 1)
        lineKey = session_.entities[static_cast<size_t>(lineFrom)].id + "|" +
                  session_.entities[static_cast<size_t>(lineTo)].id;
    }
    const auto remembered = lineKey.empty() ? memory.sides.end() : memory.sides.find(lineKey);

    const FrameRequest request = idRequest();
    const double pixels = static_cast<double>(request.width) * request.height;
    const double target = targetShare(shot) * pixels;
    FrameBuffers buffers;
    std::vector<int> counts(session_.entities.size() + 1, 0);

    // A shot is told by the shooter and its target in one picture, the point of view's death
    // by its attacker striking it.
    const bool firing = isShot(frame);
    const bool blow = isDeathBlow(frame) && !secondaries.empty() && secondaries.front() != main;
    auto judge = [&](CandidateCamera& candidate, double bonus) {
      if (!lineKey.empty() && remembered != memory.sides.end()) {
        const int side = sideOf(lineA, lineB, glm::dvec2(candidate.camera.position));
        candidate.offSide = side != 0 && side != remembered->second;
      }
      if (candidate.usable) {
        views_.renderInto(candidate.camera, frame.tick, -1, request, buffers);
        std::fill(counts.begin(), counts.end(), 0);
        bool cut = false;
        const int first = secondaries.empty() ? -1 : secondaries.front();
        const double w = buffers.width, h = buffers.height;
        for (int y = 0; y < buffers.height; ++y) {
          for (int x = 0; x < buffers.width; ++x) {
            const uint32_t id = buffers.ids[static_cast<size_t>(y) * buffers.width + x];
            if (id == 0 || id >= counts.size()) continue;
            ++counts[id];
            const bool edge = x == 0 || y == 0 || x == buffers.width - 1 || y == buffers.height - 1;
            if (static_cast<int>(id) == main + 1) {
              cut = cut || edge;
              candidate.mainBox.add(x / w, y / h, 1 / w, 1 / h);
            } else if (static_cast<int>(id) == first + 1) {
              candidate.secondaryBox.add(x / w, y / h, 1 / w, 1 / h);
            }
          }
        }
        for (int entity : secondaries) {
          if (entity == main) continue;
          const int seen = counts[static_cast<size_t>(entity) + 1];
          candidate.secondaryPixels += seen;
          if (seen > 0) ++candidate.secondariesSeen;
        }
        candidate.mainPixels =
            main >= 0 ? counts[static_cast<size_t>(main) + 1] : candidate.secondaryPixels;
        candidate.mainCut = cut;
        // Visibility of the main entity first, then of the secondaries.
        double score = 0;
        if (candidate.mainPixels > 0)
          score += 100 + 40 * std::min(1.0, candidate.mainPixels / target);
        if (cut) score -= 30;
        // A subject that fills the picture (the camera pressed against it by a wall) leaves
        // no room for its words or its surroundings: farther is better, even from behind.
        // A shooter seen over its shoulder is big by design, whatever the shot's size.
        const double crowded =
            4 * (firing ? std::max(target, targetShare(Shot::kMedium) * pixels) : target);
        if (candidate.mainPixels > crowded)
          score -= 40 * std::min(1.0, (candidate.mainPixels - crowded) / (0.5 * pixels));
        if (!secondaries.empty())
          score += 20.0 * candidate.secondariesSeen / static_cast<double>(secondaries.size()) +
                   10 * std::min(1.0, candidate.secondaryPixels / target);
        if (main >= 0) {
          // Faces read better than backs; conversations want them.
          const double towardCamera = std::cos(radians(candidate.angle - facing));
          score += (frame.frontView ? 40 : 3) * (1 + towardCamera) / 2;
        }
        if (candidate.advanced) score -= 5;
        if (candidate.blind) score -= 10;
        if ((firing || blow) && !secondaries.empty() && candidate.secondariesSeen == 0) score -= 60;
        // An item the frame does not show (a weapon on the floor before the lens) filling much
        // of the picture hides what it does show: readers asked whose gun it was.
        const double strangers = static_cast<double>(strangerPixels(counts, main, secondaries));
        if (strangers > kMostStrangers * pixels)
          score -= 40 * std::min(1.0, (strangers - kMostStrangers * pixels) / (0.2 * pixels));
        candidate.score = score + bonus;
      }
    };
    const int count = std::max(1, config_.candidates);
    for (int i = 0; i < count; ++i) {
      CandidateCamera candidate;
      candidate.angle = std::fmod(facing + 360.0 * i / count, 360.0);
      candidate.usable = placeCamera(spatial, centre, candidate.angle, distanceFor(shot),
                                     elevationFor(shot), candidate);
      judge(candidate, 0);
      solution.candidates.push_back(candidate);
    }
    // A shot is best seen over the shooter's shoulder: from behind and a little above it, the
    // target across the picture. So is the point of view's death blow struck from afar, from its
    // killer's (one at arm's length would hide its victim).
    if ((firing || blow) && main >= 0 && !secondaries.empty() && shot != Shot::kCloseUp &&
        state[static_cast<size_t>(secondaries.front())].present) {
      const int from = firing ? main : secondaries.front(),
                to = firing ? secondaries.front() : main;
      const glm::dvec3 shooter = feetOf(state[static_cast<size_t>(from)]);
      const glm::dvec3 target = feetOf(state[static_cast<size_t>(to)]);
      const glm::dvec2 away = glm::dvec2(shooter - target);
      if (glm::length(away) > (firing ? 32 : kFarBlow)) {
        const glm::dvec2 back = glm::normalize(away), across{-back.y, back.x};
        const glm::dvec3 seen = target + glm::dvec3(0, 0, centreHeight(shot));
        for (const double side : {1.0, -1.0}) {
          CandidateCamera candidate;
          const glm::dvec2 xy = glm::dvec2(shooter) + back * config_.shoulderBack +
                                across * side * config_.shoulderSide;
          const int sector = spatial.sectorAt(xy);
          if (sector < 0) continue;
          const world::SectorHeights& heights = spatial.heights(sector);
          const double low = heights.floor + config_.headroom,
                       high = heights.ceiling - config_.headroom;
          if (high <= low) continue;
          const glm::dvec3 eye{xy.x, xy.y,
                               std::clamp(shooter.z + config_.shoulderHeight, low, high)};
          if (!spatial.lineOfSight(eye, seen)) continue;
          candidate.camera = lookAt(eye, glm::mix(shooter + glm::dvec3(0, 0, 32), seen, 0.6));
          candidate.angle =
              std::fmod(degrees(std::atan2(xy.y - centre.y, xy.x - centre.x)) + 360.0, 360.0);
          candidate.usable = true;
          judge(candidate, config_.shoulderBonus);
          solution.candidates.push_back(candidate);
        }
      }
    }
    // The best usable candidate on the kept side; on no such one, the best usable at all.
    for (bool keepSide : {true, false}) {
      for (size_t i = 0; i < solution.candidates.size(); ++i) {
        const CandidateCamera& candidate = solution.candidates[i];
        if (!candidate.usable || (keepSide && candidate.offSide)) continue;
        if (solution.chosen < 0 ||
            candidate.score > solution.candidates[static_cast<size_t>(solution.chosen)].score)
          solution.chosen = static_cast<int>(i);
      }
      if (solution.chosen >= 0) break;
    }
    if (solution.chosen < 0) solution.chosen = 0;  // nothing sees the centre: the first, as placed
    const CandidateCamera& chosen = solution.candidates[static_cast<size_t>(solution.chosen)];
    if (!lineKey.empty() && remembered == memory.sides.end()) {
      const int side = sideOf(lineA, lineB, glm::dvec2(chosen.camera.position));
      if (side != 0) memory.sides[lineKey] = side;
    }
  }

  CandidateCamera& chosen = solution.candidates[static_cast<size_t>(solution.chosen)];
  if (chosen.usable && main >= 0 && boxShare(shot) > 0) {
    // What must stay in the picture with the subject: the one it acts on (the target of a
    // shot, the item picked up; a part of the attacker of the point of view's death blow, so
    // that a blow from afar does not leave its victim a speck), not the one it speaks to (that
    // is the reverse shot's) nor the killer of a victim shown falling (the frame before showed
    // it striking).
    const bool fall = (frame.idiom == "firing" && !isShot(frame)) ||
                      (frame.idiom == "death" && !isDeathBlow(frame));
    const Keep keep = shot == Shot::kCloseUp || frame.frontView || fall ? Keep::kSubject
                      : isDeathBlow(frame)                              ? Keep::kSecondaryPart
                                                                        : Keep::kSecondary;
    // A body going down is not magnified into blocks of pixels: its fall is seen whole.
    constexpr double kFallZoom = 2;
    frameTheShot(frame.tick, shot, main, keep, chosen, fall ? kFallZoom : kMostZoom);
  }
  solution.camera = chosen.camera;
  solution.pose = poseOf(chosen);
  return solution;
}

CameraPose CameraSolver::poseOf(const CandidateCamera& chosen) {
  CameraPose pose;
  pose.x = rounded(chosen.camera.position.x, 100);
  pose.y = rounded(chosen.camera.position.y, 100);
  pose.z = rounded(chosen.camera.position.z, 100);
  pose.yaw = rounded(chosen.camera.yaw, 1000);
  pose.pitch = rounded(chosen.camera.pitch, 1000);
  pose.fov = rounded(chosen.camera.verticalFov, 1000);
  pose.mainPixels = chosen.mainPixels;
  pose.mainCut = chosen.mainCut;
  return pose;
}

CandidateCamera CameraSolver::seenFrom(const CameraPose& pose, int tick, int main,
                                       FrameBuffers& buffers) {
  CandidateCamera candidate;
  candidate.camera = cameraOf(pose);
  candidate.usable = true;
  views_.renderInto(candidate.camera, tick, -1, idRequest(), buffers);
  seeMain(buffers, main, candidate);
  return candidate;
}

CameraPose CameraSolver::fromTheSameEye(const FrameDirective& frame, const CameraPose& before) {
  const int main = session_.findEntity(frame.main);
  if (main < 0) return before;
  FrameBuffers buffers;
  CandidateCamera candidate = seenFrom(before, frame.tick, main, buffers);
  if (candidate.mainPixels == 0) return before;  // gone from that eye: the picture as it was
  // A little closer at most: a falling body magnified until it fills its share again would be
  // blocks of pixels, not a figure.
  constexpr double kMomentZoom = 1.5;
  frameTheShot(frame.tick, frame.shot, main, Keep::kSubject, candidate, kMomentZoom);
  return poseOf(candidate);
}

std::optional<CameraPose> CameraSolver::fromTheShot(const FrameDirective& fall,
                                                    const CameraPose& shot,
                                                    const std::string& shotBy) {
  // The most of the fall's picture its shooter may cover.
  constexpr double kMostShooterInFall = 0.08;
  const int main = session_.findEntity(fall.main);
  if (main < 0) return std::nullopt;
  FrameBuffers buffers;
  CandidateCamera candidate = seenFrom(shot, fall.tick, main, buffers);
  if (candidate.mainPixels == 0 || candidate.mainCut) return std::nullopt;
  // Closer than a moment's narrowing (fromTheSameEye): a target across the room becomes a
  // figure going down.
  constexpr double kShotToFallZoom = 3;
  frameTheShot(fall.tick, fall.shot, main, Keep::kSubject, candidate, kShotToFallZoom);
  // The shooter, near that eye, must not fill the fall's picture, nor anything else than the
  // ones going down (an item before the lens).
  views_.renderInto(candidate.camera, fall.tick, -1, idRequest(), buffers);
  const double pixels = static_cast<double>(buffers.ids.size());
  const int shooter = session_.findEntity(shotBy);
  if (shooter >= 0) {
    const auto covered =
        std::count(buffers.ids.begin(), buffers.ids.end(), static_cast<uint32_t>(shooter) + 1);
    if (static_cast<double>(covered) > kMostShooterInFall * pixels) return std::nullopt;
  }
  std::vector<int> counts(session_.entities.size() + 1, 0);
  for (const uint32_t id : buffers.ids)
    if (id > 0 && id < counts.size()) ++counts[id];
  std::vector<int> falling;  // the fall's other victims
  for (size_t k = 1; k < fall.secondary.size(); ++k)
    falling.push_back(session_.findEntity(fall.secondary[k]));
  if (shooter >= 0) falling.push_back(shooter);  // counted above, on its own bound
  if (static_cast<double>(strangerPixels(counts, main, falling)) > kMostStrangers * pixels)
    return std::nullopt;
  return poseOf(candidate);
}

long CameraSolver::strangerPixels(const std::vector<int>& counts, int main,
                                  const std::vector<int>& shown) const {
  long strangers = 0;
  for (size_t id = 1; id < counts.size() && id <= session_.entities.size(); ++id) {
    const int entity = static_cast<int>(id) - 1;
    if (session_.entities[static_cast<size_t>(entity)].entityClass == "item" && entity != main &&
        std::find(shown.begin(), shown.end(), entity) == shown.end())
      strangers += counts[id];
  }
  return strangers;
}

FrameRequest CameraSolver::idRequest() const {
  FrameRequest request;
  request.width = config_.scoreWidth;
  request.height = config_.scoreHeight;
  request.buffers = kIdBuffer;
  request.antialiasing = Antialiasing::kNone;
  return request;
}

void CameraSolver::frameTheShot(int tick, Shot shot, int main, Keep keep, CandidateCamera& chosen,
                                double mostZoom) {
  const ShareBox subject = chosen.mainBox;  // from the render that scored it
  if (subject.empty()) return;
  ShareBox kept = subject;
  const ShareBox& other = chosen.secondaryBox;
  if (keep == Keep::kSecondary) kept.add(other);
  if (keep == Keep::kSecondaryPart && !other.empty()) {
    const double w = (other.x1 - other.x0) / 3, h = (other.y1 - other.y0) / 3;
    const double x = std::clamp((subject.x0 + subject.x1) / 2, other.x0 + w / 2, other.x1 - w / 2);
    const double y = std::clamp((subject.y0 + subject.y1) / 2, other.y0 + h / 2, other.y1 - h / 2);
    kept.add(x - w / 2, y - h / 2, w, h);
  }
  const bool close = shot == Shot::kCloseUp;
  // The narrowest view that keeps what must be seen inside the picture, up to the one whose
  // subject covers its share: a close-up keeps the head near the top, the others are centred.
  double best = 1, bestX = 0.5, bestY = 0.5, covered = 0;
  for (double k = 1; k <= mostZoom; k *= 1.04) {
    const double aimX = (kept.x0 + kept.x1) / 2;
    const double aimY =
        close ? std::min((subject.y0 + subject.y1) / 2, subject.y0 + (0.5 - 2 * kFrameMargin) / k)
              : (kept.y0 + kept.y1) / 2;
    const double low = kFrameMargin, high = 1 - kFrameMargin;
    const bool fits = zoomed(kept.x0, aimX, k) >= low && zoomed(kept.x1, aimX, k) <= high &&
                      zoomed(kept.y0, aimY, k) >= low &&
                      (close || zoomed(kept.y1, aimY, k) <= high);
    if (!fits && k > 1) break;
    best = k;
    bestX = aimX;
    bestY = aimY;
    const double width = std::clamp(zoomed(subject.x1, aimX, k), 0.0, 1.0) -
                         std::clamp(zoomed(subject.x0, aimX, k), 0.0, 1.0);
    const double height = std::clamp(zoomed(subject.y1, aimY, k), 0.0, 1.0) -
                          std::clamp(zoomed(subject.y0, aimY, k), 0.0, 1.0);
    covered = width * height;
    if (covered >= boxShare(shot)) break;
  }
  if (best <= 1.0001) return;
  const FrameRequest request = idRequest();
  Camera camera = chosen.camera;
  const glm::dvec3 aim = directionThroughPixel(camera, request.width, request.height,
                                               bestX * request.width, bestY * request.height);
  const double half = radians(camera.verticalFov) / 2;
  camera =
      lookAt(camera.position, camera.position + aim, 2 * degrees(std::atan(std::tan(half) / best)));
  FrameBuffers buffers;
  views_.renderInto(camera, tick, -1, request, buffers);
  CandidateCamera framed;
  seeMain(buffers, main, framed);
  if (framed.mainPixels == 0) return;  // turned away from it: keep the wider view
  chosen.camera = camera;
  chosen.mainPixels = framed.mainPixels;
  chosen.mainCut = framed.mainCut;
}

void solveCameras(DirectingScript& script, CameraSolver& solver, ProgressBar* progress) {
  long done = 0;
  for (SceneDirective& scene : script.scenes) {
    SceneMemory memory;
    memory.pov = script.pov;
    for (size_t i = 0; i < scene.frames.size(); ++i) {
      FrameDirective& frame = scene.frames[i];
      // Text that goes on is shown in the same picture; a moment of a moment-to-moment run (a
      // fall) from the eye of the run's first frame, so that only time moves, a little closer
      // if need be. Another idiom's frame may come between (the killer's own fall).
      const FrameDirective* before = i > 0 ? &scene.frames[i - 1] : nullptr;
      const FrameDirective* opening = nullptr;
      for (size_t j = i; frame.transition == Transition::kMoment && j-- > 0;) {
        const FrameDirective& earlier = scene.frames[j];
        if (earlier.idiom != frame.idiom || earlier.main != frame.main) continue;
        if (earlier.transition != Transition::kMoment) {
          if (earlier.camera) opening = &earlier;
          break;
        }
      }
      const bool sameView = before && before->camera && frame.continued;
      // A kill's fall right after the shot at it: from the shot's eye, onto the victim.
      const bool fallAfterShot =
          before && before->camera && isShot(*before) && frame.idiom == "firing" &&
          !isShot(frame) && frame.transition != Transition::kMoment &&
          std::find(before->secondary.begin(), before->secondary.end(), frame.main) !=
              before->secondary.end();
      std::optional<CameraPose> fromShot;
      if (!sameView && !opening && fallAfterShot)
        fromShot = solver.fromTheShot(frame, *before->camera, before->main);
      if (sameView) {
        frame.camera = scene.frames[i - 1].camera;
      } else if (fromShot) {
        frame.camera = fromShot;
      } else if (opening) {
        frame.camera = solver.fromTheSameEye(frame, *opening->camera);
      } else {
        const CameraSolution solution = solver.solve(frame, memory, FileLoc{script.source, 0});
        frame.camera = solution.pose;
        if (solution.outsideTheEyes) frame.shot = Shot::kMedium;
        // Another player's words said over its shot (sayOverOwnShots) where no eye sees the one
        // it shoots: a shot at nothing would leave the reader asking at what; they are words.
        if (isShot(frame) && !frame.balloons.empty() && frame.main != script.pov &&
            solution.chosen >= 0 &&
            solution.candidates[static_cast<size_t>(solution.chosen)].secondariesSeen == 0) {
          const BalloonDirective& line = frame.balloons.front();
          const Session& session = solver.session();
          frame.idiom = "conversation";
          frame.transition = Transition::kAction;
          frame.soundEffect.clear();
          frame.secondary.clear();
          frame.description =
              capitalized(entityName(session, session.findEntity(line.speaker))) + " speaks" +
              (line.addressee.empty()
                   ? std::string()
                   : " to " + entityName(session, session.findEntity(line.addressee)));
        }
      }
      if (progress) progress->update(++done);
    }
  }
}

}  // namespace gamecomic::director
