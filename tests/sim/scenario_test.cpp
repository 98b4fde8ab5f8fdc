#include "sim/scenario.h"

#include <catch2/catch.hpp>
#include <fstream>

#include "core/error.h"
#include "support/test_paths.h"

using namespace gamecomic;

namespace {

std::filesystem::path writeScenario(const std::string& name, const std::string& text) {
  const auto path = testing::scratchDir("scenario-" + name) / (name + ".toml");
  std::ofstream(path) << text;
  return path;
}

std::string errorOf(const std::filesystem::path& path) {
  try {
    sim::readScenario(path);
  } catch (const InputError& error) {
    return error.what();
  }
  return "accepted";
}

}  // namespace

TEST_CASE("the shipped scenarios read") {
  for (const char* name : {"demo", "deathmatch", "e1m1"}) {
    const auto scenario = sim::readScenario(testing::sourceDir() / "samples/scenarios" /
                                            (std::string(name) + ".toml"));
    CHECK_FALSE(scenario.players.empty());
  }
  const auto demo = sim::readScenario(testing::sourceDir() / "samples/scenarios/demo.toml");
  CHECK(demo.map == "MAP01");
  CHECK(demo.seconds == 160);
  CHECK(demo.players.at(1).color == "blue");
  CHECK(demo.lines.size() == 3);
  CHECK(*demo.lines.at(0).atSeconds == 1.5);
  CHECK(demo.date == "2026-03-14T15:09:26");  // its books say when it was played
  const std::string bad =
      errorOf(writeScenario("date", "map = \"MAP01\"\ndate = \"14/03/2026\"\n"));
  CHECK_THAT(bad, Catch::Contains("date.toml:2:") && Catch::Contains("is not YYYY-MM-DD"));
}

TEST_CASE("a player named after a colour is drawn in it, the others in the default colours") {
  std::vector<std::string> colors;
  for (const auto& player : sim::defaultPlayers({"green", "blue", "alice", "bob", "red"}))
    colors.push_back(player.color);
  CHECK(colors == std::vector<std::string>{"green", "blue", "brown", "red", "red"});
  const auto path = writeScenario("colors", "[[player]]\nid = \"blue\"\n[[player]]\nid = \"x\"\n");
  const auto read = sim::readScenario(path);
  CHECK(read.players.at(0).color == "blue");
  CHECK(read.players.at(1).color == "blue");  // the second player's default
  CHECK(errorOf(writeScenario("purple", "[[player]]\nid = \"a\"\ncolor = \"purple\"\n"))
            .find(":3: 'player.color': 'purple' is not one of green, indigo, brown, red, blue, "
                  "gray, yellow, orange, white") != std::string::npos);
}

TEST_CASE("an unknown scenario key is refused with its line and a suggestion") {
  const auto path = writeScenario("typo", "map = \"MAP01\"\nsecond = 30\n");
  CHECK(errorOf(path) == path.string() + ":2: unknown key 'second' (did you mean 'seconds'?)");
}

TEST_CASE("an unknown key inside a player is refused with its line") {
  const auto path = writeScenario("player", "[[player]]\nid = \"green\"\ncolour = \"green\"\n");
  CHECK(errorOf(path) == path.string() + ":3: unknown key 'player.colour' (did you mean 'color'?)");
}

TEST_CASE("bad scenario values are refused with their line") {
  CHECK(errorOf(writeScenario("seconds", "seconds = -5\n"))
            .find(":1: 'seconds': must be between 1 and 3600") != std::string::npos);
  CHECK(errorOf(writeScenario("mode", "mode = \"ctf\"\n"))
            .find(":1: 'mode': 'ctf' is not one of coop, deathmatch") != std::string::npos);
  CHECK(errorOf(writeScenario("dup", "[[player]]\nid = \"a\"\n[[player]]\nid = \"a\"\n"))
            .find(":4: 'player.id': a second player with id 'a'") != std::string::npos);
  CHECK(errorOf(writeScenario(
                    "speaker",
                    "[[player]]\nid = \"a\"\n[[line]]\nspeaker = \"b\"\ntext = \"hi\"\nat = 1\n"))
            .find(":4: 'line.speaker': 'b' is not one of the players") != std::string::npos);
}

TEST_CASE("a scenario's own items are read, and a kind nobody can pick up is refused") {
  const auto demo = sim::readScenario(testing::sourceDir() / "samples/scenarios/demo.toml");
  REQUIRE(demo.items.size() == 1);
  CHECK(demo.items[0].kind == "invulnerability");
  CHECK(demo.items[0].loc.line > 0);
  const std::string bad = errorOf(writeScenario(
      "item-kind", "map = \"MAP01\"\n[[item]]\nkind = \"invulnerabilty\"\nx = 0\ny = 0\n"));
  CHECK_THAT(bad, Catch::Contains("item-kind.toml:3:") &&
                      Catch::Contains("did you mean 'invulnerability'"));
  const std::string nowhere =
      errorOf(writeScenario("item-place", "[[item]]\nkind = \"medikit\"\nx = 5\n"));
  CHECK_THAT(nowhere, Catch::Contains("item-place.toml:") && Catch::Contains("needs x and y"));
}
