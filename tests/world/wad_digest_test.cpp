// The WAD's SHA-1 against the one a log gives: computed by OpenSSL, checked before any drawing.
#include "world/wad_digest.h"

#include <catch2/catch.hpp>
#include <cctype>
#include <fstream>

#include "support/test_paths.h"
#include "world/wad.h"
#include "world/wad_search.h"

using namespace gamecomic;
namespace fs = std::filesystem;

TEST_CASE("a WAD's SHA-1 is the file's") {
  const fs::path dir = testing::scratchDir("wad-digest");
  std::ofstream(dir / "abc.wad") << "abc";
  CHECK(world::wadSha1(dir / "abc.wad") == "a9993e364706816aba3e25717850c26c9cd0d89d");
  CHECK_THROWS_AS(world::wadSha1(dir / "missing.wad"), InputError);
}

TEST_CASE("a WAD that is not the one the log was played in is refused, naming both digests") {
  const fs::path wad = world::kFreedoom2Path;
  if (!fs::exists(wad)) FAIL(wad.string() << " is not installed (Debian package freedoom)");
  const std::string digest = world::wadSha1(wad);
  Session session;
  session.source = "s.xml";
  session.world.wad = wad.string();
  session.world.map = "MAP01";
  session.world.loc.line = 3;
  std::string upper = digest;
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  session.world.wadSha1 = upper;  // any case
  CHECK(world::wadSha1(world::wadOfSession(session, "s.xml", {}, false)) == digest);
  session.world.wadSha1 = std::string(40, '0');
  CHECK_THROWS_WITH(world::wadOfSession(session, "s.xml", {}, false),
                    Catch::StartsWith("s.xml:3:") && Catch::Contains(std::string(40, '0')) &&
                        Catch::Contains(digest) && Catch::Contains("--any-wad"));
  CHECK(world::wadSha1(world::wadOfSession(session, "s.xml", {}, true)) == digest);
  // A map the WAD does not have is the log's line's fault.
  session.world.map = "MAP99";
  CHECK_THROWS_WITH(world::wadOfSession(session, "s.xml", {}, true),
                    Catch::StartsWith("s.xml:3: the map 'MAP99' is not in freedoom2.wad") &&
                        Catch::Contains("MAP09"));
  session.world.wad.clear();
  CHECK_THROWS_WITH(world::wadOfSession(session, "s.xml", {}, false),
                    Catch::Contains("names no wad"));
}

TEST_CASE("a WAD named as a folder is told as such") {
  const fs::path dir = testing::scratchDir("wad-folder");
  fs::create_directories(dir / "doom");
  CHECK_THROWS_WITH(world::findWad(dir / "doom", dir, {"s.toml", 1}),
                    Catch::StartsWith("s.toml:1:") && Catch::Contains("a folder, not a WAD file"));
}
