#include "scener/profile.h"

#include "core/strict_toml.h"

namespace gamecomic::scener {
namespace {

constexpr NumberRange kWeightRange{0, 1e6};
constexpr NumberRange kSecondsRange{0, 3600};
constexpr NumberRange kSigmaRange{0.01, 600};

void readKinds(StrictTable& kinds, Profile& profile) {
  for (const std::string& kind : kinds.keys()) {
    std::optional<StrictTable> table = kinds.table(kind);
    if (!table) kinds.fail(kind, "expected a table such as { weight = 1, duration = 0.5 }");
    KindWeight defaults;
    if (const auto found = profile.kinds.find(kind); found != profile.kinds.end())
      defaults = found->second;
    KindWeight& weight = profile.kinds[kind];
    weight.weight = table->number("weight", defaults.weight, kWeightRange);
    const bool weightGiven = table->has("weight");
    weight.targetWeight = table->number(
        "target_weight", weightGiven ? weight.weight : defaults.targetWeight, kWeightRange);
    weight.duration = table->number("duration", defaults.duration, kSecondsRange);
    table->finish();
  }
  kinds.finish();
}

void readNumbers(StrictTable& table, std::map<std::string, double>& out, NumberRange range) {
  for (const std::string& key : table.keys()) out[key] = table.number(key, 0, range);
  table.finish();
}

Profile readProfile(const TomlDocument& document) {
  Profile profile = defaultProfile();
  profile.source = document.name();
  StrictTable root = document.root();

  if (auto proximity = root.table("proximity")) {
    profile.radius = proximity->number("radius", profile.radius, {0, 1e6});
    profile.proximityWeight = proximity->number("weight", profile.proximityWeight, kWeightRange);
    proximity->finish();
  }
  if (auto kinds = root.table("kinds")) readKinds(*kinds, profile);
  if (auto importance = root.table("importance")) {
    profile.defaultImportance =
        importance->number("default", profile.defaultImportance, kWeightRange);
    if (auto classes = importance->table("class"))
      readNumbers(*classes, profile.classImportance, kWeightRange);
    if (auto ids = importance->table("entity"))
      readNumbers(*ids, profile.entityImportance, kWeightRange);
    importance->finish();
  }
  if (auto location = root.table("location")) {
    profile.spikeSeconds = location->number("spike", profile.spikeSeconds, kSecondsRange);
    if (auto passages = location->table("passage"))
      readNumbers(*passages, profile.passageHeight, kWeightRange);
    location->finish();
  }
  if (auto scenes = root.table("scenes")) {
    profile.sceneSigma = scenes->number("sigma", profile.sceneSigma, kSigmaRange);
    profile.granularity = scenes->number("granularity", profile.granularity, {-1e6, 1e6});
    scenes->finish();
  }
  if (auto events = root.table("events")) {
    profile.eventSigma = events->number("sigma", profile.eventSigma, kSigmaRange);
    profile.eventFloor = events->number("floor", profile.eventFloor, kWeightRange);
    for (int level = 1; level <= 4; ++level) {
      const std::string key = "level" + std::to_string(level);
      double& quantile = profile.levelQuantiles[level - 1];
      quantile = events->number(key, quantile, {0, 1});
    }
    for (int level = 2; level <= 4; ++level) {
      if (profile.levelQuantiles[level - 1] >= profile.levelQuantiles[level - 2]) {
        events->fail("level" + std::to_string(level),
                     "the quantile of level " + std::to_string(level) +
                         " must be below that of level " + std::to_string(level - 1) +
                         " (a finer level has a lower threshold)");
      }
    }
    events->finish();
  }
  root.finish();
  return profile;
}

}  // namespace

double Profile::importanceOf(const Entity& entity) const {
  if (const auto found = entityImportance.find(entity.id); found != entityImportance.end())
    return found->second;
  if (const auto found = classImportance.find(entity.entityClass); found != classImportance.end()) {
    return found->second;
  }
  return defaultImportance;
}

double Profile::weightOf(const std::string& kind, bool target) const {
  const auto found = kinds.find(kind);
  if (found == kinds.end()) return 0;
  return target ? found->second.targetWeight : found->second.weight;
}

Profile defaultProfile() {
  Profile profile;
  // weight, target weight, duration (seconds; 0 for durative kinds)
  profile.kinds = {
      {"see", {1, 0.5, 0}},    {"shoot", {3, 3, 1}},    {"hit", {4, 5, 1}},
      {"kill", {6, 6, 2}},     {"die", {6, 6, 2}},      {"pickup", {1, 0.5, 1}},
      {"say", {3, 3, 3}},      {"shield", {2, 2, 0}},   {"enter", {0, 0, 0}},
      {"door", {0.5, 0.5, 0}}, {"lift", {0.5, 0.5, 0}}, {"spawn", {0.5, 0.5, 1}},
  };
  profile.classImportance = {{"player", 1}, {"monster", 0.8}, {"item", 0.1}, {"projectile", 0.1}};
  profile.passageHeight = {{"door", 6},    {"stairs", 4},  {"lift", 4},
                           {"outdoor", 8}, {"opening", 2}, {"teleport", 8}};
  return profile;
}

Profile loadProfile(const std::filesystem::path& path) {
  return readProfile(TomlDocument::load(path));
}

Profile parseProfile(const std::string& text, const std::string& name) {
  return readProfile(TomlDocument::parse(text, name));
}

}  // namespace gamecomic::scener
