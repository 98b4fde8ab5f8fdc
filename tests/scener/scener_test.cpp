// The scener on stories with planted structure and on generated sessions (paper §5).
#include "scener/scener.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "core/error.h"
#include "core/random.h"
#include "log/replay.h"
#include "planted.h"
#include "support/synthetic_log.h"

using namespace gamecomic;
using namespace gamecomic::scener;

namespace {

ScenedStory storyOf(const Session& session, const std::string& pov,
                    const Profile& profile = defaultProfile(),
                    std::vector<std::string>* warnings = nullptr) {
  const InteractionScript script = buildInteractionScript(session, profile, 0);
  return sceneStory(session, script, profile,
                    {.pov = pov, .logPath = "planted.xml", .logHash = "0"}, warnings);
}

// The full segmentation: [start, end] of every scene, kept or not.
std::vector<std::pair<int, int>> segmentsOf(const ScenedStory& story) {
  std::vector<std::pair<int, int>> out;
  for (size_t i = 0; i <= story.cuts.size(); ++i) {
    out.push_back({i == 0 ? 0 : story.cuts[i - 1],
                   i == story.cuts.size() ? story.lastTick : story.cuts[i] - 1});
  }
  return out;
}

const Scene* sceneAt(const ScenedStory& story, int tick) {
  for (const Scene& scene : story.scenes) {
    if (scene.start <= tick && tick <= scene.end) return &scene;
  }
  return nullptr;
}

// A scene begins where h rises to the granularity and ends where it falls below it: at cuts (or
// the ends of the story), h at or above the granularity all through.
void checkScenesAtCuts(const ScenedStory& story) {
  const auto isCut = [&](int t) {
    return std::find(story.cuts.begin(), story.cuts.end(), t) != story.cuts.end();
  };
  for (const Scene& scene : story.scenes) {
    CHECK((scene.start == 0 || isCut(scene.start)));
    CHECK((scene.end == story.lastTick || isCut(scene.end + 1)));
    for (int t = scene.start; t <= scene.end; ++t)
      REQUIRE(story.sceneSignal[static_cast<size_t>(t)] >= story.granularity);
    if (scene.start > 0)
      CHECK(story.sceneSignal[static_cast<size_t>(scene.start) - 1] < story.granularity);
  }
}

}  // namespace

TEST_CASE("planted fights give exactly the planted scenes, the walks between them") {
  const testing::PlantedStory planted = testing::plantedFights();
  const ScenedStory story = storyOf(planted.session, "green");
  const double width = story.sceneSigma * story.tickrate;
  // Each walk from one room to the next lies between scenes; scenes begin and end at cuts.
  for (const int passage : planted.passages) CHECK(sceneAt(story, passage) == nullptr);
  checkScenesAtCuts(story);
  REQUIRE(story.scenes.size() == planted.fights.size());
  for (size_t i = 0; i < planted.fights.size(); ++i) {
    const Scene& scene = story.scenes[i];
    CHECK(scene.start <= planted.fights[i].first);
    CHECK(scene.end >= planted.fights[i].second - 1);
    REQUIRE_FALSE(scene.events.empty());
    CHECK(scene.participants.front().name == "m" + std::to_string(i + 1));
    for (const InterestingEvent& event : scene.events) {
      CHECK(event.start >= planted.fights[i].first - 3 * width);
      CHECK(event.end <= planted.fights[i].second + 3 * width);
    }
  }
  CHECK(story.scenes[0].zones == std::vector<std::string>{"hall"});
  CHECK(story.scenes[1].zones == std::vector<std::string>{"yard"});
  CHECK(story.scenes[2].zones == std::vector<std::string>{"cellar"});
}

TEST_CASE("every tick of the story lies in exactly one scene") {
  const Session session =
      testing::makeSyntheticSession({.ticks = 3000, .entities = 40, .zones = 8, .seed = 3});
  for (const char* pov : {"green", "blue", "m3"}) {
    const ScenedStory story = storyOf(session, pov);
    std::vector<int> count(static_cast<size_t>(story.lastTick) + 1, 0);
    for (const auto& [start, end] : segmentsOf(story)) {
      REQUIRE(start <= end);
      for (int t = start; t <= end; ++t) ++count[t];
    }
    for (int t = 0; t <= story.lastTick; ++t) REQUIRE(count[t] == 1);
    // The scenes kept are scenes of that segmentation.
    const auto segments = segmentsOf(story);
    for (const Scene& scene : story.scenes) {
      CHECK(segments.at(scene.number - 1) == std::make_pair(scene.start, scene.end));
    }
  }
}

TEST_CASE("raising a kind's weight makes a scene of that kind interesting") {
  testing::SessionBuilder builder;
  builder.zone("hall").zone("yard").zone("cellar");
  builder.entity("green", "player", 0, 0)
      .entity("blue", "player", 9000, 0)
      .entity("m1", "monster", 150, 0);
  // A long fight, a quiet walk, a talk over the radio with blue, a walk, another long fight.
  builder.event(35, "see", "green", "m1", true).event(1800, "see", "green", "m1", false);
  for (int t = 40; t < 1800; t += 40) builder.event(t, "shoot", "green", "m1");
  builder.move(1800, "m1", 30000, 0);
  builder.enter(2150, "green", "yard", "door");
  for (int t = 2500; t < 2900; t += 140) builder.event(t, "say", "blue", "green");
  builder.enter(3250, "green", "cellar", "door");
  builder.move(3600, "m1", 150, 0);
  builder.event(3600, "see", "green", "m1", true).event(5400, "see", "green", "m1", false);
  for (int t = 3610; t < 5400; t += 40) builder.event(t, "shoot", "green", "m1");
  const Session session = builder.build(5600);

  const ScenedStory quiet = storyOf(session, "green");
  CHECK(quiet.scenes.size() == 2);
  CHECK(sceneAt(quiet, 2700) == nullptr);

  Profile loud = defaultProfile();
  loud.kinds["say"].targetWeight = 40;
  const ScenedStory talk = storyOf(session, "green", loud);
  const Scene* scene = sceneAt(talk, 2700);
  REQUIRE(scene != nullptr);
  CHECK(scene->participants.front().name == "blue");
  CHECK(scene->level == 1);
}

TEST_CASE("changing the point of view changes the segmentation") {
  const testing::PlantedStory planted = testing::plantedFights();
  const ScenedStory green = storyOf(planted.session, "green");
  const ScenedStory blue = storyOf(planted.session, "blue");
  CHECK(green.cuts != blue.cuts);
  REQUIRE(blue.scenes.size() == 1);
  CHECK(blue.scenes[0].participants.front().name == "m2");
  CHECK(green.interactionLevel != blue.interactionLevel);
}

TEST_CASE("a scene with no interesting event is left out") {
  testing::SessionBuilder builder;
  builder.zone("hall").zone("yard").zone("cellar");
  builder.entity("green", "player", 0, 0)
      .entity("m1", "monster", 150, 0)
      .entity("m2", "monster", 30000, 0);
  for (const int start : {35, 3700}) {
    builder.move(start, "m1", 150, 0).event(start, "see", "green", "m1", true);
    for (int t = start + 5; t < start + 1500; t += 40) builder.event(t, "shoot", "green", "m1");
    builder.event(start + 1500, "see", "green", "m1", false).move(start + 1500, "m1", 30000, 0);
  }
  builder.enter(1900, "green", "yard", "door");
  // A dull meeting: m2 comes near and is seen, nothing more.
  builder.move(2300, "m2", 100, 0).event(2300, "see", "green", "m2", true);
  builder.event(2900, "see", "green", "m2", false).move(2900, "m2", 30000, 0);
  builder.enter(3300, "green", "cellar", "door");
  const Session session = builder.build(5400);
  const ScenedStory story = storyOf(session, "green");
  REQUIRE(story.scenes.size() == 2);
  CHECK(story.scenes[1].number >= story.scenes[0].number + 2);  // something left out between
  CHECK(sceneAt(story, 2600) == nullptr);
  checkScenesAtCuts(story);
}

TEST_CASE(
    "levels of detail are monotone: every event of a level lies inside one of the next level") {
  const Session session =
      testing::makeSyntheticSession({.ticks = 3000, .entities = 40, .zones = 8, .seed = 9});
  const ScenedStory story = storyOf(session, "green");
  for (int level = 1; level < kLevelsOfDetail; ++level) {
    CHECK(story.thresholds[level - 1] >= story.thresholds[level]);
    const auto coarse = findInterestingEvents(story, levelThreshold(story, level));
    const auto fine = findInterestingEvents(story, levelThreshold(story, level + 1));
    for (const SceneEvents& scene : coarse) {
      for (const InterestingEvent& event : scene.events) {
        CHECK(event.level <= level);
        bool inside = false;
        for (const SceneEvents& other : fine) {
          for (const InterestingEvent& wider : other.events) {
            inside = inside || (wider.start <= event.start && event.end <= wider.end);
          }
        }
        CHECK(inside);
      }
    }
  }
  // The events in the story are those of level 4, each tagged with its coarsest level.
  const auto detailed = findInterestingEvents(story, levelThreshold(story, 4));
  REQUIRE(detailed.size() == story.scenes.size());
  for (size_t i = 0; i < detailed.size(); ++i) CHECK(detailed[i].events == story.scenes[i].events);
}

TEST_CASE("the sync state holds every present entity at the scene's first tick") {
  const Session session =
      testing::makeSyntheticSession({.ticks = 2000, .entities = 30, .zones = 6, .seed = 4});
  const ScenedStory story = storyOf(session, "green");
  REQUIRE_FALSE(story.scenes.empty());
  const Replay replay(session);
  for (const Scene& scene : story.scenes) {
    const std::vector<EntityState> state = replay.stateAt(scene.start);
    size_t present = 0;
    for (size_t e = 0; e < state.size(); ++e) {
      if (!state[e].present) continue;
      REQUIRE(present < scene.sync.size());
      const SyncState& sync = scene.sync[present++];
      CHECK(sync.entity == session.entities[e].id);
      CHECK(sync.x == state[e].x);
      CHECK(sync.y == state[e].y);
      CHECK(sync.health == state[e].health);
      CHECK(sync.zone == (state[e].zone >= 0 ? session.zones[state[e].zone].id : ""));
    }
    CHECK(present == scene.sync.size());
  }
}

TEST_CASE("an unknown point of view is refused with the list of entity ids") {
  const testing::PlantedStory planted = testing::plantedFights();
  try {
    storyOf(planted.session, "gren");
    FAIL("no error");
  } catch (const InputError& error) {
    CHECK(std::string(error.what()) ==
          "planted.xml: no entity 'gren' to take as the point of view (did you mean 'green'?); "
          "the entities are green, blue, m1, m2, m3");
  }
}

TEST_CASE("a kind the profile does not name weighs 0, with one warning per kind") {
  testing::SessionBuilder builder;
  builder.entity("green", "player", 0, 0).entity("blue", "player", 9000, 0);
  builder.event(10, "dance", "green", "blue")
      .event(20, "dance", "blue", "green")
      .event(30, "wave", "green", "blue");
  const Session session = builder.build(100);
  std::vector<std::string> warnings;
  const ScenedStory story = storyOf(session, "green", defaultProfile(), &warnings);
  REQUIRE(warnings.size() == 2);
  CHECK(warnings[0] ==
        "planted.xml:12: event kind 'dance' is not in the profile built-in profile; it weighs 0");
  CHECK(warnings[1].find("'wave'") != std::string::npos);
  for (const double l : story.interactionLevel) CHECK(l == 0);
}

TEST_CASE("the weights of the profile change the interaction level") {
  const testing::PlantedStory planted = testing::plantedFights();
  Profile profile = defaultProfile();
  const ScenedStory before = storyOf(planted.session, "green", profile);
  profile.kinds["shoot"].weight *= 2;
  profile.classImportance["monster"] = 0.4;
  const ScenedStory after = storyOf(planted.session, "green", profile);
  // Shoot doubled and the monster's importance halved: shoot stays, the rest halves.
  for (const PovInteraction& shot : before.interactions) {
    if (shot.kind != "shoot") continue;
    const int t = shot.start;
    double shooting = 0;
    for (const PovInteraction& other : before.interactions) {
      if (other.kind == "shoot" && other.start <= t && t <= other.end) shooting += other.weight;
    }
    CHECK(shooting > 0);
    CHECK(after.interactionLevel[t] ==
          Approx(shooting + (before.interactionLevel[t] - shooting) / 2));
  }
}

TEST_CASE("random planted fights and walks give the planted scenes, the walks between them") {
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    Rng rng(seed);
    testing::SessionBuilder builder;
    const int fights = static_cast<int>(rng.uniformInt(2, 5));
    for (int z = 0; z <= fights; ++z) builder.zone("z" + std::to_string(z));
    builder.entity("green", "player", 0, 0);
    for (int f = 0; f < fights; ++f) builder.entity("m" + std::to_string(f), "monster", 30000, 0);
    std::vector<int> passages;
    int t = static_cast<int>(rng.uniformInt(1, 200));
    for (int f = 0; f < fights; ++f) {
      const std::string monster = "m" + std::to_string(f);
      const int end = t + static_cast<int>(rng.uniformInt(15 * 35, 40 * 35));
      builder.move(t, monster, rng.uniform(60, 250), rng.uniform(-100, 100));
      builder.event(t, "see", "green", monster, true);
      for (int shot = t + 3; shot < end; shot += static_cast<int>(rng.uniformInt(10, 60))) {
        builder.event(shot, "shoot", "green", monster);
        if (rng.chance(0.4)) builder.event(shot + 2, "hit", monster, "green");
      }
      builder.event(end, "see", "green", monster, false).move(end, monster, 30000, 0);
      t = end;
      if (f + 1 == fights) break;
      const int walk = static_cast<int>(rng.uniformInt(14 * 35, 25 * 35));
      const int passage = t + walk / 3 + static_cast<int>(rng.uniformInt(0, walk / 3));
      const char* vias[] = {"door", "stairs", "lift", "outdoor"};
      builder.enter(passage, "green", "z" + std::to_string(f + 1), vias[rng.uniformInt(0, 3)]);
      passages.push_back(passage);
      t += walk;
    }
    const Session session = builder.build(t + static_cast<int>(rng.uniformInt(1, 20 * 35)));
    const ScenedStory story = storyOf(session, "green");
    INFO("seed " << seed);
    for (const int passage : passages) CHECK(sceneAt(story, passage) == nullptr);
    checkScenesAtCuts(story);
    CHECK(story.scenes.size() == static_cast<size_t>(fights));
  }
}
