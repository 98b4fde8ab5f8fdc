// The camera solver (paper §7, Figure 7): a frame directive becomes explicit camera parameters.
//
// The shot gives a distance; `candidates` positions on a circle around the centre point (the
// main entity, or the point between it and its secondary, or the frame's point) at a height
// that suits the shot, kept between the floor and the ceiling there; a camera that cannot see
// the centre advances toward it until it does; the 180° rule removes those on the wrong side of
// the scene's line of action (a ray with no place in sight of the centre keeps its nearest
// place inside the map, penalized); the rest are scored on low-resolution id renders by the pixels
// of the main entity (cut by the frame edge: penalized), then of the secondaries; the best wins,
// the first on a tie. The one chosen is then framed to the shot's size (frameTheShot).
// First-person shots are taken at the main entity's eyes.
#pragma once

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "artifacts/camera.h"
#include "artifacts/view_renderer.h"
#include "core/progress.h"
#include "director/directing.h"
#include "log/replay.h"
#include "log/session.h"
#include "world/world.h"

namespace gamecomic::director {

struct SolverConfig {
  int candidates = 18;   // positions on the circle
  int scoreWidth = 160;  // the id renders that score them: best of the panels' own shape
  int scoreHeight = 120;
  double closeUpDistance = 64;  // map units from the centre, per shot
  double mediumDistance = 120;
  double longDistance = 240;
  double wideDistance = 480;
  double advanceStep = 16;  // how far a blocked camera moves toward the centre at a time
  double nearest = 24;      // no camera nearer the centre than this
  double headroom = 6;      // kept between a camera and its floor or ceiling
  // Over the shoulder of a shooter: how far behind it, to its side and above its feet, and the
  // score that puts such a camera before the circle's.
  double shoulderBack = 56;
  double shoulderSide = 22;
  double shoulderHeight = 52;
  double shoulderBonus = 30;
};

// Scores at scoreHeight rows and as many columns as the panels' own shape gives, so that what a
// candidate is seen to show is what the panel shows.
SolverConfig solverConfigFor(int panelWidth, int panelHeight);

// A box in a picture, as shares of its width and height; empty until something is added.
struct ShareBox {
  double x0 = 1, y0 = 1, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  void add(double x, double y, double w, double h) {
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x + w);
    y1 = std::max(y1, y + h);
  }
  void add(const ShareBox& other) {
    if (!other.empty()) add(other.x0, other.y0, other.x1 - other.x0, other.y1 - other.y0);
  }
};

// One sampled camera and how it fared.
struct CandidateCamera {
  Camera camera;
  double angle = 0;       // degrees around the centre, from east
  bool usable = false;    // inside the map and in sight of the centre
  bool advanced = false;  // it moved toward the centre past an obstacle
  bool blind = false;     // no place on its ray sees the centre: the nearest place inside the
                          // map, left to the id render to judge
  bool offSide = false;   // on the far side of the 180° line
  int mainPixels = 0;     // pixels of the main entity (of the secondaries for a point frame)
  bool mainCut = false;   // the main entity touches the edge of the picture
  int secondaryPixels = 0;
  int secondariesSeen = 0;
  ShareBox mainBox;       // where the main entity is in its id render
  ShareBox secondaryBox;  // and the first secondary
  double score = 0;
};

struct CameraSolution {
  std::vector<CandidateCamera> candidates;  // one for first-person shots
  int chosen = -1;                          // index into candidates
  Camera camera;                            // the chosen one
  CameraPose pose;                          // the same, rounded, with its visibility
  // A first-person frame whose eyes see none of its secondaries is taken from outside, as a
  // medium shot: the eyes would show an empty room.
  bool outsideTheEyes = false;
};

// What a scene remembers between its frames: for each pair of entities on a line of action,
// the side the camera took first (+1 left of the line from the first to the second, -1 right).
struct SceneMemory {
  std::string pov;  // the point of view's id: its line to whoever it faces comes first
  std::map<std::string, int> sides;
};

class CameraSolver {
 public:
  // REQUIRES: world, session and views outlive the solver; views show that session. Doors and
  // lifts stand as they do at each frame's tick (world::mapAtTick), for sight lines.
  CameraSolver(const world::World& world, const Session& session, ViewRenderer& views,
               SolverConfig config = {});
  ~CameraSolver();

  // Throws InputError (at where) when the frame names an entity the session lacks.
  CameraSolution solve(const FrameDirective& frame, SceneMemory& memory, const FileLoc& where);
  // The frame seen from the eye of the pose before it (a moment later: only time moves), turned
  // and narrowed a little, never widened, toward its main entity's share again; the pose
  // as it is when that eye no longer sees the main entity.
  CameraPose fromTheSameEye(const FrameDirective& frame, const CameraPose& before);
  // A victim's fall seen from the eye of the shot at it, turned and narrowed onto it (further
  // than fromTheSameEye: a target across the room becomes the figure that falls), so that the
  // reader finds in the fall the one the shot was aimed at; nullopt where that eye does not
  // see it whole or its shooter (shotBy) would fill much of the picture.
  std::optional<CameraPose> fromTheShot(const FrameDirective& fall, const CameraPose& shot,
                                        const std::string& shotBy);

  ViewRenderer& views() { return views_; }
  const Session& session() const { return session_; }
  const SolverConfig& config() const { return config_; }

 private:
  // The sight lines of the map as it stands at a tick.
  struct MapState;
  const world::Spatial& spatialAt(int tick);
  double distanceFor(Shot shot) const;
  // The request of the low-resolution id renders that score and frame the candidates.
  FrameRequest idRequest() const;
  // The camera of a pose as a candidate, scored by its id render at tick (left in buffers) for
  // how it sees the main entity.
  CandidateCamera seenFrom(const CameraPose& pose, int tick, int main, FrameBuffers& buffers);
  static CameraPose poseOf(const CandidateCamera& chosen);
  // The most of a picture items a frame does not name may cover before a camera is marked down
  // for them (or a fall's eye refused).
  static constexpr double kMostStrangers = 0.10;
  // The pixels of an id render (counts: by id, entity + 1) of items neither main nor shown.
  long strangerPixels(const std::vector<int>& counts, int main,
                      const std::vector<int>& shown) const;
  // Frames the chosen camera to the shot's size: from the same eye (so nothing new stands in
  // the way), it turns to the subject and narrows its field of view until the main entity's
  // box covers the shot's share of the picture, keeping the first secondary in the picture too
  // as keep says.
  enum class Keep {
    kSubject,        // the main entity alone
    kSecondary,      // the first secondary too, however small that leaves the subject
    kSecondaryPart,  // a third of the first secondary's box, on its side nearest the subject (a
                     // killer's shoulder in the corner of its victim's picture)
  };
  // mostZoom: the most the field of view narrows (at most, Doom's divided by kMostZoom).
  static constexpr double kMostZoom = 5;
  void frameTheShot(int tick, Shot shot, int main, Keep keep, CandidateCamera& chosen,
                    double mostZoom = kMostZoom);
  bool placeCamera(const world::Spatial& spatial, glm::dvec3 centre, double angle, double distance,
                   double elevation, CandidateCamera& candidate) const;

  const world::World& world_;
  const Session& session_;
  ViewRenderer& views_;
  std::unique_ptr<MapState> mapState_;  // the last one used: frames come in time order
  SolverConfig config_;
  Replay replay_;
};

// Solves the camera of every frame of the script, scene by scene with a memory per scene; a
// first-person frame that sees nobody it should becomes a medium shot. Throws InputError at the
// script when a frame names an entity the session lacks.
void solveCameras(DirectingScript& script, CameraSolver& solver, ProgressBar* progress = nullptr);

}  // namespace gamecomic::director
