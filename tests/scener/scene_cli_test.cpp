// gamecomic scene: the command on the sample log and on planted logs.
#include <catch2/catch.hpp>

#include "core/atomic_file.h"
#include "log/writer.h"
#include "planted.h"
#include "scener/scened_io.h"
#include "support/test_paths.h"

using namespace gamecomic;

namespace {

std::string quoted(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

}  // namespace

TEST_CASE("gamecomic scene writes a scened log and its plot for the sample log") {
  const auto dir = testing::scratchDir("scene-sample");
  const auto log = testing::sourceDir() / "samples/logs/courtyard.xml";
  for (const char* plot : {"plot.svg", "plot.png"}) {
    const auto result =
        testing::runProgram("scene " + quoted(log) + " --pov green --no-cache --plot " +
                            quoted(dir / plot) + " -o " + quoted(dir / "green.xml"));
    INFO(result.output);
    REQUIRE(result.status == 0);
    CHECK(std::filesystem::file_size(dir / plot) > 1000);
  }
  const scener::ScenedStory story = scener::readScened(dir / "green.xml");
  CHECK(story.pov == "green");
  CHECK(std::filesystem::equivalent(scener::sessionLogPath(story, dir / "green.xml"), log));
  CHECK(readWholeFile(dir / "plot.png").substr(1, 3) == "PNG");
  CHECK(readWholeFile(dir / "plot.svg").find("<svg") != std::string::npos);
}

TEST_CASE("a cached run gives the same bytes as an uncached one") {
  const auto dir = testing::scratchDir("scene-cache");
  writeSessionFile(testing::plantedFights().session, dir / "planted.xml");
  const std::string common = "scene " + quoted(dir / "planted.xml") + " --pov green ";
  const auto uncached =
      testing::runProgram(common + "--no-cache -o " + quoted(dir / "uncached.xml"));
  REQUIRE(uncached.status == 0);
  CHECK(uncached.output.find("computed") != std::string::npos);
  const auto first = testing::runProgram(common + "--cache-dir " + quoted(dir / "cache") + " -o " +
                                         quoted(dir / "first.xml"));
  REQUIRE(first.status == 0);
  CHECK(first.output.find("computed and cached") != std::string::npos);
  const auto second = testing::runProgram(common + "--cache-dir " + quoted(dir / "cache") + " -o " +
                                          quoted(dir / "second.xml"));
  REQUIRE(second.status == 0);
  CHECK(second.output.find("from the cache") != std::string::npos);
  CHECK(readWholeFile(dir / "first.xml") == readWholeFile(dir / "uncached.xml"));
  CHECK(readWholeFile(dir / "second.xml") == readWholeFile(dir / "uncached.xml"));
}

TEST_CASE("gamecomic scene refuses an unknown point of view, listing the entity ids") {
  const auto dir = testing::scratchDir("scene-pov");
  writeSessionFile(testing::plantedFights().session, dir / "planted.xml");
  const auto result = testing::runProgram("scene " + quoted(dir / "planted.xml") +
                                          " --pov red --no-cache -o " + quoted(dir / "red.xml"));
  CHECK(result.status == 1);
  CHECK(result.output.find("no entity 'red' to take as the point of view") != std::string::npos);
  CHECK(result.output.find("the entities are green, blue, m1, m2, m3") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "red.xml"));
}

TEST_CASE("gamecomic scene refuses a bad profile with its line, and a plot of another kind") {
  const auto dir = testing::scratchDir("scene-profile");
  writeSessionFile(testing::plantedFights().session, dir / "planted.xml");
  writeFileAtomically(dir / "bad.toml", "[scenes]\nsigma = -2\n");
  const std::string common = "scene " + quoted(dir / "planted.xml") + " --pov green --no-cache ";
  const auto bad = testing::runProgram(common + "--profile " + quoted(dir / "bad.toml") + " -o " +
                                       quoted(dir / "g.xml"));
  CHECK(bad.status == 1);
  CHECK(bad.output.find("bad.toml:2: 'scenes.sigma': must be between") != std::string::npos);
  const auto plot = testing::runProgram(common + "--plot " + quoted(dir / "plot.pdf") + " -o " +
                                        quoted(dir / "g.xml"));
  CHECK(plot.status == 2);
  CHECK(plot.output.find("must end in .svg or .png") != std::string::npos);
}

TEST_CASE("a finer granularity from the command line cuts more scenes") {
  const auto dir = testing::scratchDir("scene-granularity");
  writeSessionFile(testing::plantedFights().session, dir / "planted.xml");
  const std::string common = "scene " + quoted(dir / "planted.xml") + " --pov green --no-cache ";
  REQUIRE(
      testing::runProgram(common + "--granularity=-100 -o " + quoted(dir / "coarse.xml")).status ==
      0);
  REQUIRE(testing::runProgram(common + "--granularity 0.5 -o " + quoted(dir / "fine.xml")).status ==
          0);
  const scener::ScenedStory coarse = scener::readScened(dir / "coarse.xml");
  CHECK(coarse.cuts.empty());
  CHECK(coarse.scenes.size() == 1);
  CHECK(scener::readScened(dir / "fine.xml").scenes.size() ==
        testing::plantedFights().fights.size());
}
