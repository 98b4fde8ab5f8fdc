// The WAD's SHA-1 against the one a log gives: computed by OpenSSL, checked before any drawing.
#include "world/wad_digest.h"

#include <catch2/catch.hpp>
#include <fstream>

#include "support/test_paths.h"

using namespace gamecomic;
namespace fs = std::filesystem;

TEST_CASE("a WAD's SHA-1 is the file's") {
  const fs::path dir = testing::scratchDir("wad-digest");
  std::ofstream(dir / "abc.wad") << "abc";
  CHECK(world::wadSha1(dir / "abc.wad") == "a9993e364706816aba3e25717850c26c9cd0d89d");
  CHECK_THROWS_AS(world::wadSha1(dir / "missing.wad"), InputError);
}

TEST_CASE("a WAD that is not the one the log was played in is refused, naming both digests") {
  const fs::path dir = testing::scratchDir("wad-digest-check");
  std::ofstream(dir / "map.wad") << "abc";
  Session session;
  session.source = (dir / "s.xml").string();
  session.world.wad = "map.wad";
  session.world.loc.line = 3;
  session.world.wadSha1 = "A9993E364706816ABA3E25717850C26C9CD0D89D";  // any case
  CHECK(world::wadOfSession(session, dir / "s.xml", {}, false) == dir / "map.wad");
  session.world.wadSha1 = std::string(40, '0');
  CHECK_THROWS_WITH(world::wadOfSession(session, dir / "s.xml", {}, false),
                    Catch::StartsWith((dir / "s.xml").string() + ":3:") &&
                        Catch::Contains(std::string(40, '0')) &&
                        Catch::Contains("a9993e364706816aba3e25717850c26c9cd0d89d") &&
                        Catch::Contains("--any-wad"));
  CHECK(world::wadOfSession(session, dir / "s.xml", {}, true) == dir / "map.wad");
  // No digest in the log: nothing to check.
  session.world.wadSha1.clear();
  CHECK(world::wadOfSession(session, dir / "s.xml", dir / "map.wad", false) == dir / "map.wad");
  session.world.wad.clear();
  CHECK_THROWS_WITH(world::wadOfSession(session, dir / "s.xml", {}, false),
                    Catch::Contains("names no wad"));
}
