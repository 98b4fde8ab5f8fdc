#include "scener/scener.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/error.h"
#include "core/text.h"
#include "log/replay.h"
#include "scener/series.h"

namespace gamecomic::scener {
namespace {

// l(pov, t) for t in 0 .. lastTick. Sums are kept in whole millionths so that an interaction
// that ends leaves no rounding residue behind.
std::vector<double> interactionLevelOf(const InteractionScript& script,
                                       const std::vector<double>& weights, int pov) {
  const int length = script.lastTick + 1;
  std::vector<long long> change(static_cast<size_t>(length) + 1, 0);
  const auto iHood = script.iHood(pov);
  for (size_t i = 0; i < iHood.size(); ++i) {
    const long long micro = std::llround(weights[i] * 1e6);
    change[iHood[i].start] += micro;
    change[iHood[i].end] -= micro;
  }
  std::vector<double> level(static_cast<size_t>(length));
  long long sum = 0;
  for (int t = 0; t < length; ++t) {
    sum += change[t];
    level[t] = static_cast<double>(sum) / 1e6;
  }
  return level;
}

SyncState syncStateOf(const Session& session, int entity, const EntityState& state) {
  SyncState sync;
  sync.entity = session.entities[entity].id;
  sync.x = state.x;
  sync.y = state.y;
  sync.z = state.z;
  sync.angle = state.angle;
  sync.health = state.health;
  sync.armor = state.armor;
  sync.weapon = state.weapon;
  if (state.zone >= 0 && state.zone < static_cast<int>(session.zones.size()))
    sync.zone = session.zones[state.zone].id;
  sync.shielded = state.shielded;
  return sync;
}

}  // namespace

int findPointOfView(const Session& session, const std::string& pov) {
  const int index = session.findEntity(pov);
  if (index >= 0) return index;
  std::vector<std::string> ids;
  for (const Entity& entity : session.entities) ids.push_back(entity.id);
  throw InputError(FileLoc{session.source, 0},
                   "no entity '" + pov + "' to take as the point of view" + didYouMean(pov, ids) +
                       "; the entities are " + join(ids, ", "));
}

ScenedStory sceneStory(const Session& session, const InteractionScript& script,
                       const Profile& profile, const ScenerConfig& config,
                       std::vector<std::string>* warnings) {
  assert(script.entityCount == static_cast<int>(session.entities.size()) &&
         script.lastTick == session.lastTick());
  const int pov = findPointOfView(session, config.pov);
  const double tickrate = session.tickrate;
  if (warnings) {
    for (const FirstUse& kind : script.unnamedKinds) {
      warnings->push_back(FileLoc{session.source, kind.line}.str() + ": event kind '" + kind.name +
                          "' is not in the profile " + profile.source + "; it weighs 0");
    }
    for (const FirstUse& passage : script.passages) {
      if (!profile.passageHeight.count(passage.name)) {
        warnings->push_back(FileLoc{session.source, passage.line}.str() + ": passage '" +
                            passage.name + "' is not in the profile " + profile.source +
                            "; its change of location counts 0");
      }
    }
  }

  ScenedStory story;
  story.logPath = config.logPath;
  story.logHash = config.logHash;
  story.pov = config.pov;
  story.tickrate = session.tickrate;
  story.lastTick = script.lastTick;
  story.sceneSigma = profile.sceneSigma;
  story.eventSigma = profile.eventSigma;
  story.eventFloor = profile.eventFloor;
  story.granularity = config.granularity.value_or(profile.granularity);

  // The weight of each interval of the point of view's iHood.
  const auto iHood = script.iHood(pov);
  std::vector<double> kindWeight(script.kinds.size() * 2, 0);
  for (size_t k = 0; k < script.kinds.size(); ++k) {
    kindWeight[2 * k] =
        k == kProximityKind ? profile.proximityWeight : profile.weightOf(script.kinds[k], false);
    kindWeight[2 * k + 1] =
        k == kProximityKind ? profile.proximityWeight : profile.weightOf(script.kinds[k], true);
  }
  const double povImportance = profile.importanceOf(session.entities[pov]);
  std::vector<double> weights(iHood.size());
  for (size_t i = 0; i < iHood.size(); ++i) {
    const Interaction& interaction = iHood[i];
    const double importance = interaction.other >= 0
                                  ? profile.importanceOf(session.entities[interaction.other])
                                  : povImportance;
    weights[i] = kindWeight[2 * interaction.kind + interaction.target] * importance;
    if (weights[i] <= 0) continue;
    PovInteraction out;
    out.kind = script.kinds[interaction.kind];
    if (interaction.other >= 0) out.other = session.entities[interaction.other].id;
    out.target = interaction.target != 0;
    out.start = interaction.start;
    out.end = interaction.end - 1;
    out.weight = roundToStep(weights[i]);
    story.interactions.push_back(std::move(out));
  }

  // l, s, h and the smoothed l.
  const std::vector<double> level = interactionLevelOf(script, weights, pov);
  const int length = static_cast<int>(level.size());
  std::vector<double> lessLocation = level;
  const int halfSpike = static_cast<int>(std::floor(profile.spikeSeconds * tickrate / 2));
  std::vector<double> spikes(level.size(), 0);
  for (const LocationChange& move : script.movesOf(pov)) {
    double height = 0;
    if (move.passage >= 0) {
      const auto found = profile.passageHeight.find(script.passages[move.passage].name);
      if (found != profile.passageHeight.end()) height = found->second;
    }
    for (int t = std::max(0, move.tick - halfSpike);
         t <= std::min(length - 1, move.tick + halfSpike); ++t) {
      spikes[t] = std::max(spikes[t], height);
    }
  }
  for (int t = 0; t < length; ++t) lessLocation[t] -= spikes[t];
  story.interactionLevel.resize(level.size());
  std::transform(level.begin(), level.end(), story.interactionLevel.begin(), roundToStep);
  story.sceneSignal = gaussianSmooth(lessLocation, profile.sceneSigma * tickrate);
  for (double& value : story.sceneSignal) value = roundToStep(value);
  story.smoothedLevel = gaussianSmooth(level, profile.eventSigma * tickrate);
  for (double& value : story.smoothedLevel) value = roundToStep(value);

  // Thresholds relative to the story's own distribution of smoothed l.
  std::vector<double> active;
  for (const double value : story.smoothedLevel) {
    if (value > profile.eventFloor) active.push_back(value);
  }
  for (int k = 0; k < kLevelsOfDetail; ++k) {
    story.thresholds[k] = active.empty() ? roundToStep(profile.eventFloor)
                                         : quantile(active, profile.levelQuantiles[k]);
  }

  // Every stretch of the segmentation, its events at level 4; keep the scenes (h at or above
  // the granularity) that hold an interesting event.
  story.cuts = cutScenes(story.sceneSignal, story.granularity);
  std::vector<Scene> all;
  for (size_t i = 0; i <= story.cuts.size(); ++i) {
    Scene scene;
    scene.number = static_cast<int>(i) + 1;
    scene.start = i == 0 ? 0 : story.cuts[i - 1];
    scene.end = i == story.cuts.size() ? story.lastTick : story.cuts[i] - 1;
    all.push_back(std::move(scene));
  }
  story.scenes = std::move(all);
  std::vector<SceneEvents> events =
      findInterestingEvents(story, story.thresholds[kLevelsOfDetail - 1]);
  std::vector<Scene> kept;
  for (SceneEvents& found : events) {
    Scene& segment = story.scenes[found.scene];
    // Where h is below the granularity lies between scenes, whatever happens there.
    if (story.sceneSignal[static_cast<size_t>(segment.start)] < story.granularity) continue;
    Scene scene = std::move(segment);
    scene.events = std::move(found.events);
    scene.level = kLevelsOfDetail;
    for (const InterestingEvent& event : scene.events)
      scene.level = std::min(scene.level, event.level);
    std::vector<Contribution> kinds;
    contributionsOver(story, scene.start, scene.end, scene.participants, kinds);
    kept.push_back(std::move(scene));
  }
  story.scenes = std::move(kept);

  // The synchronization states and zones: one walk through the log.
  std::vector<EntityState> state = initialState(session);
  auto tick = session.ticks.begin();
  for (Scene& scene : story.scenes) {
    while (tick != session.ticks.end() && tick->t <= scene.start)
      applyTick(session, *tick++, state);
    for (int e = 0; e < static_cast<int>(state.size()); ++e) {
      if (state[e].present) scene.sync.push_back(syncStateOf(session, e, state[e]));
    }
    auto addZone = [&](int zone) {
      if (zone < 0 || zone >= static_cast<int>(session.zones.size())) return;
      const std::string& id = session.zones[zone].id;
      if (std::find(scene.zones.begin(), scene.zones.end(), id) == scene.zones.end())
        scene.zones.push_back(id);
    };
    addZone(state[pov].zone);
    for (const LocationChange& move : script.movesOf(pov)) {
      if (move.tick > scene.start && move.tick <= scene.end) addZone(move.zone);
    }
  }
  return story;
}

}  // namespace gamecomic::scener
