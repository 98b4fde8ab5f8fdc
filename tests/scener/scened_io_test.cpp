// The scened log file: canonical writing, strict reading.
#include "scener/scened_io.h"

#include <catch2/catch.hpp>

#include "core/error.h"
#include "planted.h"
#include "scener/scener.h"
#include "support/synthetic_log.h"

using namespace gamecomic;
using namespace gamecomic::scener;

namespace {

ScenedStory storyOf(const Session& session, const std::string& pov) {
  const Profile profile = defaultProfile();
  return sceneStory(session, buildInteractionScript(session, profile, 0), profile,
                    {.pov = pov, .logPath = "logs/session.xml", .logHash = "00ff"});
}

std::string errorOf(const std::string& text) {
  try {
    parseScened(text, "s.xml");
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

int lineOf(const std::string& text, const std::string& needle) {
  const size_t at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

}  // namespace

TEST_CASE("a scened log reads back as the same story and writes the same bytes") {
  const Session session =
      testing::makeSyntheticSession({.ticks = 2000, .entities = 30, .zones = 6, .seed = 6});
  const ScenedStory story = storyOf(session, "green");
  REQUIRE_FALSE(story.scenes.empty());
  const std::string text = formatScened(story);
  const ScenedStory read = parseScened(text, "s.xml");
  CHECK(read == story);
  CHECK(formatScened(read) == text);
  CHECK(read.source == "s.xml");
  // The director's events at any level are the same from the file as from memory.
  for (int level = 1; level <= kLevelsOfDetail; ++level) {
    const auto fromFile = findInterestingEvents(read, levelThreshold(read, level));
    const auto fromMemory = findInterestingEvents(story, levelThreshold(story, level));
    REQUIRE(fromFile.size() == fromMemory.size());
    for (size_t i = 0; i < fromFile.size(); ++i) CHECK(fromFile[i].events == fromMemory[i].events);
  }
}

TEST_CASE("the session log is found relative to the scened file") {
  ScenedStory story;
  story.logPath = "logs/session.xml";
  CHECK(sessionLogPath(story, "out/green.xml") == std::filesystem::path("out/logs/session.xml"));
  story.logPath = "/data/session.xml";
  CHECK(sessionLogPath(story, "out/green.xml") == std::filesystem::path("/data/session.xml"));
}

TEST_CASE("a level of detail outside 1 to 4 is a usage error") {
  ScenedStory story;
  CHECK_THROWS_AS(levelThreshold(story, 5), UsageError);
  CHECK_THROWS_AS(levelThreshold(story, 0), UsageError);
}

TEST_CASE("a scened log is refused, with its line, when") {
  const testing::PlantedStory planted = testing::plantedFights();
  const std::string good = formatScened(storyOf(planted.session, "green"));
  REQUIRE(errorOf(good) == "no error");

  SECTION("it is of another version") {
    CHECK(errorOf(replaced(good, "version=\"1\"", "version=\"2\"")) ==
          "s.xml:2: scened log version 2 is not supported; this program reads version 1");
  }
  SECTION("an attribute is unknown") {
    const std::string bad = replaced(good, "<scene n=", "<scene colour=\"red\" n=");
    CHECK(errorOf(bad) == "s.xml:" + std::to_string(lineOf(bad, "<scene ")) +
                              ": unknown attribute 'colour' in <scene>");
  }
  SECTION("a series lacks a value") {
    std::string bad = good;
    const size_t first = bad.find("<series name=\"h\">\n") + 18;
    bad.erase(first, bad.find(' ', first) + 1 - first);
    CHECK(errorOf(bad) == "s.xml:" + std::to_string(lineOf(bad, "<series name=\"h\"")) +
                              ": series 'h' has 5285 values, not one per tick (5286)");
  }
  SECTION("a number is not a number") {
    const std::string bad = replaced(good, "threshold=\"", "threshold=\"x");
    CHECK(errorOf(bad).find("attribute 'threshold' of <level> must be a finite number") !=
          std::string::npos);
  }
  SECTION("a scene does not match the cuts") {
    const std::string bad =
        replaced(good, "<scene n=\"1\" start=\"0\"", "<scene n=\"1\" start=\"1\"");
    CHECK(errorOf(bad).find("scene 1 must run from tick 0 to") != std::string::npos);
  }
  SECTION("it is not XML") { CHECK(errorOf("<scened").rfind("s.xml:1: malformed XML: ", 0) == 0); }
  SECTION("an element is unknown") {
    const std::string bad = replaced(good, "<cuts>", "<cut/><cuts>");
    CHECK(errorOf(bad).find("unknown element <cut> in <scened> (did you mean 'cuts'?)") !=
          std::string::npos);
  }
}
