// The scener (paper §5): a session log, seen from one point of view, cut into scenes.
//
//   Profile profile = loadProfile("default.toml");
//   const ContentHash logHash = ContentHash().add(logBytes);
//   ScriptResult script = obtainInteractionScript(session, logHash.value(), profile, {cacheDir});
//   ScenedStory story = sceneStory(session, script.script, profile, {.pov = "green"});
//
// l(e,t) is the sum of the weights of e's active interactions (times the other entity's
// importance), s(e,t) a spike of height c_k at each zone change, h = G * (l - s). Scenes are cut
// at the lowest tick of every stretch where h is below the granularity; interesting events are
// runs of a smoothed l at or above a level's threshold (and above the profile's floor); scenes
// with none at level 4 are left out.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "log/session.h"
#include "scener/interaction_script.h"
#include "scener/profile.h"
#include "scener/scened.h"

namespace gamecomic::scener {

struct ScenerConfig {
  std::string pov;                    // REQUIRES: the id of an entity of the session
  std::optional<double> granularity;  // Default: the profile's
  std::string logPath;                // written into the story for later stages
  std::string logHash;                // ContentHash hex of the log's bytes, written likewise
};

// Throws InputError (at the log) when the point of view is not an entity of the session,
// listing the ids. REQUIRES: script was obtained for session and profile. warnings, when given,
// receives one line per event kind or passage the profile does not name.
ScenedStory sceneStory(const Session& session, const InteractionScript& script,
                       const Profile& profile, const ScenerConfig& config,
                       std::vector<std::string>* warnings = nullptr);

// The pov check alone, to be done before any expensive work.
int findPointOfView(const Session& session, const std::string& pov);

}  // namespace gamecomic::scener
