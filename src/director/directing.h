// The directing script in memory (paper §6): for every interesting scene of a story, the frames
// that tell it, each a directive the renderer turns into a picture. The file form is
// docs/formats/directing.md; directing_io.h reads and writes it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "artifacts/camera.h"

namespace gamecomic::director {

inline constexpr int kDirectingFormatVersion = 1;

// How far the camera stands from what it shows (close-up nearest), or the eyes of the main
// entity (first-person).
enum class Shot { kCloseUp, kMedium, kLong, kWide, kFirstPerson };
// The comics transition from the previous frame to this one (§3).
enum class Transition { kMoment, kAction, kSubject, kScene };
// The layout's panel type hint (§8): B big (exposition, many entities), S small (inside an
// action-to-action sequence), F fixed (has balloons), N neutral.
enum class LayoutHint { kBig, kSmall, kFixed, kNeutral };
enum class BalloonKind { kSpeech, kShout, kWhisper };

// Words used in the file: "close-up", "action", "B", "shout" …
const char* shotName(Shot shot);
const char* transitionName(Transition transition);
const char* layoutHintName(LayoutHint hint);
const char* balloonKindName(BalloonKind kind);

struct BalloonDirective {
  std::string speaker;    // entity id
  std::string addressee;  // entity id; empty when said to nobody in particular
  std::string text;
  BalloonKind kind = BalloonKind::kSpeech;

  bool operator==(const BalloonDirective&) const = default;
};

// Where the camera is: Doom map units and degrees (Camera's conventions).
struct CameraPose {
  double x = 0, y = 0, z = 0;
  double yaw = 0;        // degrees, counter-clockwise from east
  double pitch = 0;      // degrees, positive looks up
  double fov = 0;        // vertical field of view, degrees
  int mainPixels = 0;    // pixels of the main entity in the solver's low-resolution id render
  bool mainCut = false;  // the main entity touches the edge of that render

  bool operator==(const CameraPose&) const = default;
};

// The camera a pose describes (Doom's field of view where the pose gives none).
inline Camera cameraOf(const CameraPose& pose) {
  Camera camera;
  camera.position = {pose.x, pose.y, pose.z};
  camera.yaw = pose.yaw;
  camera.pitch = pose.pitch;
  if (pose.fov > 0) camera.verticalFov = pose.fov;
  return camera;
}

struct Point3 {
  double x = 0, y = 0, z = 0;
  bool operator==(const Point3&) const = default;
};

struct FrameDirective {
  int tick = 0;
  std::string idiom;                   // the idiom that made it: "firing", "exposition" …
  std::string main;                    // entity id; empty when the frame shows a point
  std::optional<Point3> point;         // the centre when there is no main entity
  std::vector<std::string> secondary;  // entities to show if possible, most important first
  Shot shot = Shot::kMedium;
  Transition transition = Transition::kAction;
  LayoutHint hint = LayoutHint::kNeutral;
  bool frontView = false;  // the camera should face the main entity (conversations)
  bool continued = false;  // the same picture as the frame before, for text that goes on
  bool peak = false;       // a moment the story turns on: the layout gives it a tall row
  std::vector<BalloonDirective> balloons;  // in speech order
  std::string caption;
  std::string narration;  // a caption box of its own after the caption: what no picture shows
  std::string soundEffect;
  std::string description;  // plain words for alt text: "Green fires the shotgun at the imp"
  std::optional<CameraPose> camera;  // filled by the camera solver

  bool operator==(const FrameDirective&) const = default;
};

// Whether the frame is the shot of the firing idiom (the shooter firing at the one aimed at),
// not its outcome on the one hit: the shot opens the exchange, subject to subject.
inline bool isShot(const FrameDirective& frame) {
  return frame.idiom == "firing" && frame.transition == Transition::kSubject;
}

// Whether the frame is a warning: a line that names a monster ("Heavy weapon dude ahead!"),
// shown with that monster rather than as the speaker's face (the director's conversations).
inline bool isWarning(const FrameDirective& frame) {
  return frame.idiom == "conversation" && !frame.frontView;
}

// Whether the frame is the point of view's death blow: the first frame of its death, its killer
// striking; the frames after it show the fall.
inline bool isDeathBlow(const FrameDirective& frame) {
  return frame.idiom == "death" && frame.transition == Transition::kSubject;
}

struct SceneDirective {
  int number = 0;                      // the scene's number in the scened log
  int start = 0;                       // first tick
  int end = 0;                         // last tick (inclusive)
  std::string zone;                    // zone id where it opens; empty when unknown
  std::vector<FrameDirective> frames;  // ticks never decrease

  bool operator==(const SceneDirective&) const = default;
};

struct DirectingScript {
  std::string source;      // where it was read from, for messages; not written
  std::string scenedPath;  // the scened log, relative to this file's folder or absolute
  std::string logPath;     // the session log, likewise
  std::string pov;         // id of the point of view
  int level = 0;           // level of detail 1..4; 0 when an explicit threshold was given
  double threshold = 0;    // the threshold on the smoothed l that picked the events
  int tickrate = 35;
  std::vector<SceneDirective> scenes;

  bool operator==(const DirectingScript& other) const;  // everything but source
  size_t frameCount() const;
};

}  // namespace gamecomic::director
