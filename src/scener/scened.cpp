#include "scener/scened.h"

#include <algorithm>
#include <map>

#include "core/error.h"
#include "scener/series.h"

namespace gamecomic::scener {
namespace {

std::vector<Contribution> sorted(const std::map<std::string, double>& sums) {
  std::vector<Contribution> out;
  for (const auto& [name, weight] : sums) {
    const double rounded = roundToStep(weight);
    if (rounded > 0) out.push_back({name, rounded});
  }
  std::stable_sort(out.begin(), out.end(), [](const Contribution& a, const Contribution& b) {
    return a.weight > b.weight;
  });
  return out;
}

}  // namespace

bool ScenedStory::operator==(const ScenedStory& other) const {
  return logPath == other.logPath && logHash == other.logHash && pov == other.pov &&
         tickrate == other.tickrate && lastTick == other.lastTick &&
         sceneSigma == other.sceneSigma && eventSigma == other.eventSigma &&
         eventFloor == other.eventFloor && granularity == other.granularity &&
         thresholds == other.thresholds && interactionLevel == other.interactionLevel &&
         sceneSignal == other.sceneSignal && smoothedLevel == other.smoothedLevel &&
         cuts == other.cuts && interactions == other.interactions && scenes == other.scenes;
}

void contributionsOver(const ScenedStory& story, int start, int end,
                       std::vector<Contribution>& participants, std::vector<Contribution>& kinds) {
  std::map<std::string, double> byEntity, byKind;
  for (const PovInteraction& interaction : story.interactions) {
    if (interaction.start > end) break;  // sorted by start
    const int overlap = std::min(end, interaction.end) - std::max(start, interaction.start) + 1;
    if (overlap <= 0 || interaction.weight <= 0) continue;
    const double share = interaction.weight * overlap / story.tickrate;
    if (!interaction.other.empty()) byEntity[interaction.other] += share;
    byKind[interaction.kind] += share;
  }
  participants = sorted(byEntity);
  kinds = sorted(byKind);
}

std::vector<SceneEvents> findInterestingEvents(const ScenedStory& story, double threshold) {
  std::vector<SceneEvents> out;
  const auto& series = story.smoothedLevel;
  const double floor = std::max(0.0, story.eventFloor);
  auto picked = [threshold, floor](double value) { return value >= threshold && value > floor; };
  for (size_t index = 0; index < story.scenes.size(); ++index) {
    const Scene& scene = story.scenes[index];
    SceneEvents found{static_cast<int>(index), {}};
    const int last = std::min(scene.end, static_cast<int>(series.size()) - 1);
    for (int t = std::max(0, scene.start); t <= last;) {
      if (!picked(series[t])) {
        ++t;
        continue;
      }
      InterestingEvent event;
      event.start = t;
      event.peak = t;
      while (t <= last && picked(series[t])) {
        if (series[t] > series[event.peak]) event.peak = t;
        ++t;
      }
      event.end = t - 1;
      event.peakLevel = series[event.peak];
      for (int level = kLevelsOfDetail; level >= 1; --level) {
        if (event.peakLevel >= story.thresholds[level - 1]) event.level = level;
      }
      contributionsOver(story, event.start, event.end, event.participants, event.kinds);
      found.events.push_back(std::move(event));
    }
    if (!found.events.empty()) out.push_back(std::move(found));
  }
  return out;
}

double levelThreshold(const ScenedStory& story, int level) {
  if (level < 1 || level > kLevelsOfDetail) {
    throw UsageError("level of detail " + std::to_string(level) +
                     " is not one of 1 (highlights) to 4 (detailed)");
  }
  return story.thresholds[level - 1];
}

std::filesystem::path sessionLogPath(const ScenedStory& story,
                                     const std::filesystem::path& scenedFile) {
  const std::filesystem::path log(story.logPath);
  return log.is_absolute() ? log : scenedFile.parent_path() / log;
}

}  // namespace gamecomic::scener
