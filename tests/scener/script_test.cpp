// The interaction script: proximity with a grid, event intervals, and its cache on disk.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <set>

#include "core/hash.h"
#include "core/random.h"
#include "log/replay.h"
#include "log/writer.h"
#include "planted.h"
#include "scener/interaction_script.h"
#include "scener/script_cache.h"
#include "support/synthetic_log.h"
#include "support/test_paths.h"

using namespace gamecomic;
using namespace gamecomic::scener;

namespace {

std::vector<Interaction> ofKind(const InteractionScript& script, int entity,
                                const std::string& kind) {
  std::vector<Interaction> out;
  for (const Interaction& interaction : script.iHood(entity)) {
    if (script.kinds[interaction.kind] == kind) out.push_back(interaction);
  }
  return out;
}

// The ContentHash of the session's log file.
uint64_t logHash(const Session& session) {
  std::ostringstream out;
  writeSession(session, out);
  return ContentHash().add(out.str()).value();
}

}  // namespace

TEST_CASE("proximity holds inside the vicinity sphere in 3D and not beyond") {
  testing::SessionBuilder builder;
  builder.entity("green", "player", 0, 0, 0)
      .entity("near", "monster", 200, 0, 0)
      .entity("above", "monster", 0, 0, 400);
  builder.entity("corner", "monster", 184, 184, 184);  // 318.7 units away
  builder.move(100, "near", 400, 0);                   // leaves at tick 100
  builder.move(150, "above", 0, 0, 100);               // comes down at tick 150
  const Session session = builder.build(300);
  Profile profile = defaultProfile();
  profile.radius = 320;
  const InteractionScript script = buildInteractionScript(session, profile, 0);
  const auto near = ofKind(script, 0, "near");
  std::set<std::tuple<int, int, int>> found;
  for (const Interaction& i : near) found.insert({i.other, i.start, i.end});
  CHECK(found == std::set<std::tuple<int, int, int>>{{1, 0, 100}, {2, 150, 301}, {3, 0, 301}});
}

TEST_CASE("the grid finds the same neighbours as testing every pair") {
  const Session session =
      testing::makeSyntheticSession({.ticks = 400, .entities = 60, .zones = 4, .seed = 7});
  Profile profile = defaultProfile();
  profile.radius = 250;
  const InteractionScript script = buildInteractionScript(session, profile, 0);
  // Brute force over all pairs at every logged tick.
  std::set<std::tuple<int, int, int>> expected;  // (tick, a, b) near
  std::vector<EntityState> state = initialState(session);
  auto record = [&](int t) {
    for (size_t a = 0; a < state.size(); ++a) {
      for (size_t b = a + 1; b < state.size(); ++b) {
        const double dx = state[a].x - state[b].x, dy = state[a].y - state[b].y,
                     dz = state[a].z - state[b].z;
        if (state[a].present && state[b].present && dx * dx + dy * dy + dz * dz <= 250.0 * 250.0) {
          expected.insert({t, static_cast<int>(a), static_cast<int>(b)});
        }
      }
    }
  };
  record(0);
  for (const Tick& tick : session.ticks) {
    applyTick(session, tick, state);
    record(tick.t);
  }
  std::set<std::tuple<int, int, int>> actual;
  std::vector<int> logged{0};
  for (const Tick& tick : session.ticks) logged.push_back(tick.t);
  for (int a = 0; a < script.entityCount; ++a) {
    for (const Interaction& i : ofKind(script, a, "near")) {
      if (i.other < a) continue;
      for (const int t : logged) {
        if (i.start <= t && t < i.end) actual.insert({t, a, i.other});
      }
    }
  }
  CHECK(actual.size() == expected.size());
  CHECK(actual == expected);
}

TEST_CASE("an action is active for its duration, and overlapping actions are one interaction") {
  testing::SessionBuilder builder;
  builder.entity("green", "player", 0, 0).entity("m1", "monster", 9000, 0);
  builder.event(10, "shoot", "green", "m1")
      .event(30, "shoot", "green", "m1")
      .event(200, "shoot", "green", "m1");
  const Session session = builder.build(400);
  const InteractionScript script =
      buildInteractionScript(session, defaultProfile(), 0);  // shoot: 1 s
  const auto shots = ofKind(script, 0, "shoot");
  REQUIRE(shots.size() == 2);
  CHECK(shots[0] == Interaction{10, 65, 1, shots[0].kind, 0, 0});
  CHECK(shots[1] == Interaction{200, 235, 1, shots[0].kind, 0, 0});
  const auto shot = ofKind(script, 1, "shoot");
  REQUIRE(shot.size() == 2);
  CHECK(shot[0].target == 1);
  CHECK(shot[0].other == 0);
}

TEST_CASE("a durative interaction lasts from its on to its off, or to the end") {
  testing::SessionBuilder builder;
  builder.entity("green", "player", 0, 0).entity("m1", "monster", 9000, 0);
  builder.event(10, "see", "green", "m1", true).event(12, "see", "green", "m1", true);
  builder.event(50, "see", "green", "m1", false).event(60, "see", "green", "m1", false);
  builder.event(80, "see", "green", "m1", true);
  const Session session = builder.build(100);
  const auto seen = ofKind(buildInteractionScript(session, defaultProfile(), 0), 0, "see");
  REQUIRE(seen.size() == 2);
  CHECK(seen[0].start == 10);
  CHECK(seen[0].end == 50);
  CHECK(seen[1].start == 80);
  CHECK(seen[1].end == 101);
}

TEST_CASE("a script reads back from its cache file as the same script") {
  const Session session =
      testing::makeSyntheticSession({.ticks = 800, .entities = 30, .zones = 5, .seed = 2});
  const InteractionScript script = buildInteractionScript(session, defaultProfile(), 1234);
  const std::optional<InteractionScript> decoded = decodeScript(encodeScript(script), 1234);
  REQUIRE(decoded.has_value());
  CHECK(*decoded == script);
  CHECK_FALSE(decodeScript(encodeScript(script), 1235).has_value());
}

TEST_CASE("a truncated or corrupt cache file is never trusted") {
  const Session session =
      testing::makeSyntheticSession({.ticks = 200, .entities = 12, .zones = 3, .seed = 2});
  const InteractionScript script = buildInteractionScript(session, defaultProfile(), 99);
  const std::string bytes = encodeScript(script);
  for (size_t length = 0; length < bytes.size(); length += 7) {
    CHECK_FALSE(decodeScript(std::string_view(bytes).substr(0, length), 99).has_value());
  }
  Rng rng(5);
  for (int i = 0; i < 300; ++i) {
    std::string corrupt = bytes;
    corrupt[static_cast<size_t>(rng.uniformInt(0, static_cast<int64_t>(bytes.size()) - 1))] ^=
        static_cast<char>(1 + rng.uniformInt(0, 254));
    CHECK_FALSE(decodeScript(corrupt, 99).has_value());
  }
}

TEST_CASE("the cache serves a script once stored and rebuilds a corrupt one") {
  const auto dir = testing::scratchDir("scener-cache");
  const Session session =
      testing::makeSyntheticSession({.ticks = 500, .entities = 20, .zones = 4, .seed = 8});
  const uint64_t hash = logHash(session);
  const Profile profile = defaultProfile();
  const ScriptResult first = obtainInteractionScript(session, hash, profile, {dir});
  CHECK_FALSE(first.fromCache);
  CHECK(first.warning.empty());
  const ScriptResult second = obtainInteractionScript(session, hash, profile, {dir});
  CHECK(second.fromCache);
  CHECK(second.script == first.script);

  const auto path = scriptCachePath(dir, first.script.key);
  REQUIRE(std::filesystem::exists(path));
  std::ofstream(path, std::ios::binary | std::ios::trunc) << "GCSCRIPT garbage";
  const ScriptResult rebuilt = obtainInteractionScript(session, hash, profile, {dir});
  CHECK_FALSE(rebuilt.fromCache);
  CHECK(rebuilt.script == first.script);
  CHECK(obtainInteractionScript(session, hash, profile, {dir}).fromCache);
}

TEST_CASE("a changed log or profile is never served a stale script") {
  const auto dir = testing::scratchDir("scener-stale");
  Session session =
      testing::makeSyntheticSession({.ticks = 500, .entities = 20, .zones = 4, .seed = 8});
  const Profile profile = defaultProfile();
  const ScriptResult original = obtainInteractionScript(session, logHash(session), profile, {dir});

  // Another log: one more shot.
  session.ticks[100].events.push_back({.kind = "shoot", .a = 0, .b = 1});
  const uint64_t changed = logHash(session);
  const ScriptResult other = obtainInteractionScript(session, changed, profile, {dir});
  CHECK_FALSE(other.fromCache);
  CHECK(other.script == buildInteractionScript(session, profile, scriptKey(changed, profile)));
  CHECK(other.script.interactions != original.script.interactions);

  // Another radius or duration: another script.
  Profile wider = profile;
  wider.radius = 600;
  CHECK_FALSE(obtainInteractionScript(session, changed, wider, {dir}).fromCache);
  Profile longer = profile;
  longer.kinds["shoot"].duration = 3;
  CHECK_FALSE(obtainInteractionScript(session, changed, longer, {dir}).fromCache);
  // Weights are applied later, so they share the script.
  Profile heavier = profile;
  heavier.kinds["shoot"].weight = 30;
  CHECK(scriptKey(changed, heavier) == scriptKey(changed, profile));
  CHECK(obtainInteractionScript(session, changed, heavier, {dir}).fromCache);
}

TEST_CASE("a relative XDG_CACHE_HOME is not used, as the XDG specification says") {
  const char* saved = std::getenv("XDG_CACHE_HOME");
  const std::string before = saved ? saved : "";
  ::setenv("XDG_CACHE_HOME", "relative/cache", 1);
  const std::filesystem::path relative = defaultCacheDir();
  ::setenv("XDG_CACHE_HOME", "/var/cache/someone", 1);
  const std::filesystem::path absolute = defaultCacheDir();
  if (saved) {
    ::setenv("XDG_CACHE_HOME", before.c_str(), 1);
  } else {
    ::unsetenv("XDG_CACHE_HOME");
  }
  CHECK(absolute == "/var/cache/someone/gamecomic");
  CHECK(relative.string().find("relative/cache") == std::string::npos);
}

TEST_CASE("a cache folder that cannot be written gives a warning and a good script") {
  const auto dir = testing::scratchDir("scener-unwritable");
  std::ofstream(dir / "file") << "not a folder";
  const Session session =
      testing::makeSyntheticSession({.ticks = 100, .entities = 8, .zones = 2, .seed = 1});
  const ScriptResult result =
      obtainInteractionScript(session, logHash(session), defaultProfile(), {dir / "file"});
  CHECK_FALSE(result.warning.empty());
  CHECK(result.script.entityCount == 8);
}
