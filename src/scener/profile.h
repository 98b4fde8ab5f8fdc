// The scener's profile: what matters in a story (paper §5). Weights w_f and active durations
// per interaction kind, importance per entity, the vicinity radius r, the change-of-location
// heights c_k per passage kind, the Gaussian widths, the granularity and the levels of detail.
//
// Profiles are TOML files (samples/profiles/default.toml holds the defaults, with comments);
// an unknown key is an InputError with its line and the nearest known key.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <string>

#include "log/session.h"

namespace gamecomic::scener {

// How one kind of event counts as an interaction.
struct KindWeight {
  double weight = 0;        // w_f for the entity doing it (the event's a)
  double targetWeight = 0;  // w_f for the entity it is done to (b); Default: weight
  double duration = 0;      // seconds an action stays active after its outset; durative
                            // kinds (on="1" ... on="0") ignore it. At least one tick.

  bool operator==(const KindWeight&) const = default;
};

struct Profile {
  std::string source = "built-in profile";  // where it was read, for messages

  double radius = 320;           // r: radius of the vicinity sphere, map units; 0: no proximity
  double proximityWeight = 0.5;  // w_f of the proximity interaction ("near")
  std::map<std::string, KindWeight> kinds;  // by event kind; an unnamed kind weighs 0

  double defaultImportance = 0.5;                  // an entity whose class and id are unnamed
  std::map<std::string, double> classImportance;   // by entity class (player, monster, ...)
  std::map<std::string, double> entityImportance;  // by entity id; wins over the class

  double spikeSeconds = 1;                      // width of each change-of-location spike of s
  std::map<std::string, double> passageHeight;  // c_k by passage (the via of an enter event)

  double sceneSigma = 2;   // seconds: standard deviation of G in h = G * (l - s)
  double granularity = 1;  // scenes are where h is at or above this
  double eventSigma = 1;   // seconds: standard deviation of the smoothing of l for events
  double eventFloor = 2;   // no tick with a smoothed l at or below this is interesting
  // Quantiles of the story's smoothed l (over its ticks where it is above the floor) that give
  // the thresholds of levels of detail 1 (highlights) to 4 (detailed). Strictly decreasing.
  std::array<double, 4> levelQuantiles = {0.97, 0.9, 0.75, 0.5};

  // The importance of an entity: by id, else by class, else the default.
  double importanceOf(const Entity& entity) const;
  // The weight of an entity's side of an interaction of this kind (0 when unnamed).
  double weightOf(const std::string& kind, bool target) const;

  bool operator==(const Profile&) const = default;
};

// The defaults (the same values as samples/profiles/default.toml).
Profile defaultProfile();
// A profile gives only what differs from the defaults: every key it leaves out, and every kind,
// class, id or passage it does not name, keeps its default.
Profile loadProfile(const std::filesystem::path& path);
Profile parseProfile(const std::string& text, const std::string& name);

}  // namespace gamecomic::scener
