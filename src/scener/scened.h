// The scened log in memory: one story (a session seen from one point of view) cut into scenes,
// with what the director needs to pick the interesting events at any level of detail.
// The file form is docs/formats/scened.md.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace gamecomic::scener {

inline constexpr int kScenedFormatVersion = 1;
inline constexpr int kLevelsOfDetail = 4;  // 1: highlights ... 4: detailed

// An entity's or a kind's share of an interval: its weighted interaction summed over the
// interval's ticks, in weight-seconds.
struct Contribution {
  std::string name;  // entity id or interaction kind
  double weight = 0;

  bool operator==(const Contribution&) const = default;
};

// One interaction of the point of view (an interval of its iHood), weighted.
struct PovInteraction {
  std::string kind;     // event kind, or "near" for proximity
  std::string other;    // the other entity's id; empty for an action of the point of view alone
  bool target = false;  // the other entity did it to the point of view
  int start = 0;        // first tick
  int end = 0;          // last tick (inclusive)
  double weight = 0;    // w_f times the importance of the other entity

  bool operator==(const PovInteraction&) const = default;
};

struct InterestingEvent {
  int start = 0;         // first tick where the smoothed l reaches the threshold
  int peak = 0;          // the tick of the highest smoothed l (the first, on a tie)
  int end = 0;           // last tick (inclusive)
  double peakLevel = 0;  // smoothed l at the peak
  int level = 0;         // coarsest level of detail whose threshold the peak reaches; 0: none
  std::vector<Contribution> participants;  // largest first
  std::vector<Contribution> kinds;         // largest first

  bool operator==(const InterestingEvent&) const = default;
};

// The state of one present entity at a scene's first tick, so a scene can be told alone.
struct SyncState {
  std::string entity;
  double x = 0, y = 0, z = 0, angle = 0;
  int health = 0, armor = 0;
  std::string weapon;
  std::string zone;  // zone id; empty when unknown
  bool shielded = false;

  bool operator==(const SyncState&) const = default;
};

struct Scene {
  int number = 0;  // 1-based place in the full segmentation (left-out scenes keep theirs)
  int start = 0;   // first tick
  int end = 0;     // last tick (inclusive)
  int level = 0;   // coarsest level of detail with an interesting event in the scene
  std::vector<std::string> zones;          // zone ids the point of view is in, in order
  std::vector<Contribution> participants;  // who the point of view interacts with, largest first
  std::vector<SyncState> sync;             // every present entity at start, in log order
  std::vector<InterestingEvent> events;    // at the level 4 threshold, in time order

  bool operator==(const Scene&) const = default;
};

struct ScenedStory {
  std::string source;   // where it was read from, for messages; not written
  std::string logPath;  // the session log, relative to the scened file's folder or absolute
  std::string logHash;  // ContentHash hex of the session log's bytes
  std::string pov;      // id of the point-of-view entity
  int tickrate = 35;
  int lastTick = 0;        // the story covers ticks 0 .. lastTick
  double sceneSigma = 0;   // seconds, the Gaussian of h
  double eventSigma = 0;   // seconds, the smoothing of l
  double eventFloor = 0;   // no tick with a smoothed l at or below this is interesting
  double granularity = 0;  // scenes are where h is at or above this threshold
  std::array<double, kLevelsOfDetail> thresholds{};  // on smoothed l, level 1 .. 4, non-increasing
  // Per tick 0 .. lastTick, rounded to 1e-4.
  std::vector<double> interactionLevel;      // l(pov, t)
  std::vector<double> sceneSignal;           // h(pov, t) = G * (l - s)
  std::vector<double> smoothedLevel;         // G_event * l: what thresholds pick events on
  std::vector<int> cuts;                     // first tick of every scene but the first
  std::vector<PovInteraction> interactions;  // the point of view's iHood, by start
  std::vector<Scene> scenes;  // the scenes with an interesting event at level 4, in order

  bool operator==(const ScenedStory& other) const;  // everything but source
};

// The events a threshold T picks: in each scene, every maximal run of ticks where the smoothed
// l is at or above T and above the story's event floor. Monotone: a run at a higher T lies inside a
// run at a lower T. A T below the level 4 threshold finds events only in the scenes the story
// holds.
struct SceneEvents {
  int scene = 0;  // index into ScenedStory::scenes
  std::vector<InterestingEvent> events;
};
std::vector<SceneEvents> findInterestingEvents(const ScenedStory& story, double threshold);
// Who and what made up the ticks start .. end of the story (the point of view's interactions
// there), largest first.
void contributionsOver(const ScenedStory& story, int start, int end,
                       std::vector<Contribution>& participants, std::vector<Contribution>& kinds);
// The threshold of a level of detail. Throws UsageError unless 1 <= level <= 4.
double levelThreshold(const ScenedStory& story, int level);

// The session log's path as a later stage opens it: logPath, relative to the scened file's
// folder unless absolute.
std::filesystem::path sessionLogPath(const ScenedStory& story,
                                     const std::filesystem::path& scenedFile);

}  // namespace gamecomic::scener
