// gamecomic direct on a simulated session of MAP01: the whole way from a session log to a
// directing script with cameras and its pictures.
#include <catch2/catch.hpp>
#include <filesystem>

#include "core/atomic_file.h"
#include "director/directing_io.h"
#include "support/test_paths.h"

namespace gamecomic::director {
namespace {

namespace fs = std::filesystem;

TEST_CASE(
    "gamecomic direct gives every frame of a simulated MAP01 session a camera that sees its "
    "subject") {
  if (!fs::exists("/usr/share/games/doom/freedoom2.wad"))
    FAIL("freedoom2.wad is not installed (Debian package freedoom)");
  const fs::path dir = gamecomic::testing::scratchDir("direct_cli");
  const std::string log = (dir / "session.xml").string(), scened = (dir / "scened.xml").string();
  REQUIRE(gamecomic::testing::runProgram("simulate --map MAP01 --seconds 40 --seed 3 -o " + log)
              .status == 0);
  REQUIRE(gamecomic::testing::runProgram("scene " + log + " --pov green --no-cache -o " + scened)
              .status == 0);
  const std::string directing = (dir / "directing.xml").string();
  const auto result = gamecomic::testing::runProgram(
      "direct " + scened + " --lod 3 --map-picture " + (dir / "map.svg").string() +
      " --candidates-picture " + (dir / "candidates.png").string() + " --frame 2 -o " + directing);
  INFO(result.output);
  REQUIRE(result.status == 0);
  CHECK(fs::file_size(dir / "map.svg") > 1000);
  CHECK(fs::file_size(dir / "candidates.png") > 1000);

  const DirectingScript script = readDirecting(directing);
  CHECK(script.level == 3);
  CHECK(script.logPath == "session.xml");
  CHECK(script.scenedPath == "scened.xml");
  REQUIRE(!script.scenes.empty());
  size_t framed = 0, seen = 0;
  for (const SceneDirective& scene : script.scenes) {
    REQUIRE(!scene.frames.empty());
    CHECK(scene.frames.front().idiom == "exposition");
    for (const FrameDirective& frame : scene.frames) {
      REQUIRE(frame.camera);
      if (frame.main.empty() || frame.shot == Shot::kFirstPerson) continue;
      ++framed;
      seen += frame.camera->mainPixels > 0;
    }
  }
  CHECK(seen >= framed * 9 / 10);

  // The same input gives the same bytes.
  const std::string again = (dir / "again.xml").string();
  REQUIRE(gamecomic::testing::runProgram("direct " + scened + " --lod 3 -o " + again).status == 0);
  CHECK(readWholeFile(again) == readWholeFile(directing));
}

TEST_CASE("gamecomic direct wants exactly one of --lod and --threshold") {
  const fs::path dir = gamecomic::testing::scratchDir("direct_usage");
  CHECK(gamecomic::testing::runProgram("direct x.xml -o " + (dir / "d.xml").string()).status == 2);
  CHECK(gamecomic::testing::runProgram("direct x.xml --lod 5 -o " + (dir / "d.xml").string())
            .status == 2);
  CHECK(gamecomic::testing::runProgram("direct x.xml --lod 2 --threshold 3 -o " +
                                       (dir / "d.xml").string())
            .status == 2);
}

TEST_CASE("gamecomic direct on a missing scened log is an input error naming it") {
  const fs::path dir = gamecomic::testing::scratchDir("direct_missing");
  const auto result = gamecomic::testing::runProgram("direct " + (dir / "nothing.xml").string() +
                                                     " --lod 2 -o " + (dir / "d.xml").string());
  CHECK(result.status == 1);
  CHECK(result.output.find("nothing.xml") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "d.xml"));
}

}  // namespace
}  // namespace gamecomic::director
