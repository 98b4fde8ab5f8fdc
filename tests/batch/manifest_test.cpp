// The batch manifest: what each session asks for, and the manifests refused at their line.
#include "batch/manifest.h"

#include <catch2/catch.hpp>

using namespace gamecomic;
using namespace gamecomic::batch;

namespace {

Manifest parse(const std::string& text) { return parseManifest(text, "sessions.toml", "base"); }

std::string errorOf(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a manifest's sessions take book's defaults and paths relative to the manifest") {
  const Manifest manifest = parse(R"(
shards = 3
[[session]]
log = "logs/duel.xml"
pov = ["green", "blue"]
lod = [1, 2]
style-sheet = "styles/mine.toml"
truth = "logs/duel-truth.xml"
date = 2026-12-14

[[session]]
log = "/data/other.xml"
style-sheet = "manga"
date = 2026-12-14T20:15:00
seed = 7
)");
  REQUIRE(manifest.sessions.size() == 2);
  CHECK(manifest.shards == 3);
  const ManifestSession& duel = manifest.sessions[0];
  CHECK(duel.log == "base/logs/duel.xml");
  CHECK(duel.folder == "duel");
  CHECK(duel.povs == std::vector<std::string>{"green", "blue"});
  CHECK(duel.levels == std::vector<int>{1, 2});
  CHECK(duel.styleSheet == "base/styles/mine.toml");
  CHECK(duel.truth == "base/logs/duel-truth.xml");
  CHECK(duel.report);  // a truth asks for the report
  CHECK(duel.date == "2026-12-14");
  CHECK(duel.loc.line == 3);
  const ManifestSession& other = manifest.sessions[1];
  CHECK(other.log == "/data/other.xml");
  CHECK(other.folder == "other");
  CHECK(other.povs.empty());
  CHECK(other.levels == std::vector<int>{1, 2, 3, 4});
  CHECK(other.styleSheet == "manga");
  CHECK(other.date == "2026-12-14T20:15:00");
  CHECK(other.seed == 7);
  CHECK_FALSE(other.report);
}

TEST_CASE("a session's folder is its log's name made safe") {
  const Manifest manifest = parse("[[session]]\nlog = \"a/../x y.1.xml\"\n");
  CHECK(manifest.sessions[0].folder.find('/') == std::string::npos);
  CHECK(manifest.sessions[0].folder.find('.') == std::string::npos);
  CHECK(manifest.sessions[0].folder.find(' ') == std::string::npos);
}

TEST_CASE("manifests that make no batch are refused at their line") {
  CHECK(errorOf("") == "sessions.toml:1: the manifest names no [[session]]");
  CHECK_THAT(errorOf("[[session]]\npov = [\"green\"]\n"),
             Catch::Contains(":1:") && Catch::Contains("every [[session]] needs a log"));
  CHECK_THAT(errorOf("[[session]]\nlog = \"a.xml\"\nlevel = [1]\n"),
             Catch::Contains(":3:") && Catch::Contains("unknown key 'session.level'"));
  CHECK_THAT(errorOf("[[session]]\nlog = \"a.xml\"\nlod = [5]\n"),
             Catch::Contains(":3:") && Catch::Contains("between 1 and 4"));
  CHECK_THAT(errorOf("[[session]]\nlog = \"a.xml\"\nlod = []\n"),
             Catch::Contains("at least one level"));
  CHECK_THAT(errorOf("[[session]]\nlog = \"a.xml\"\npov = \"green\"\n"),
             Catch::Contains("expected an array of strings"));
  CHECK_THAT(errorOf("[[session]]\nlog = \"a.xml\"\ndate = \"yesterday\"\n"),
             Catch::Contains("expected a date"));
  CHECK_THAT(errorOf("[[session]]\nlog = \"a.xml\"\ndate = 2026-12-14T20:15:00+05:00\n"),
             Catch::Contains(":3:") && Catch::Contains("with an offset is not taken"));
  CHECK_THAT(errorOf("shards = 0\n[[session]]\nlog = \"a.xml\"\n"),
             Catch::Contains(":1:") && Catch::Contains("shards"));
  CHECK_THAT(
      errorOf("[[session]]\nlog = \"x/duel.xml\"\n[[session]]\nlog = \"y/duel.xml\"\n"),
      Catch::Contains(":3:") && Catch::Contains("session at line 1") && Catch::Contains("'duel/'"));
  CHECK_THAT(errorOf("[[session]\nlog = \"a.xml\"\n"), Catch::Contains("sessions.toml:1:"));
  CHECK(errorOf("[[session]]\nlog = \"S1.xml\"\n[[session]]\nlog = \"s1.xml\"\n") ==
        "sessions.toml:3: this session's books would go to 's1/', which is 'S1/' of the session at "
        "line 1 on file systems that ignore case: the logs' file names must differ");
  CHECK_THAT(errorOf("[[session]]\nlog = \"a.xml\"\nformats = [\"pdf\", \"epub\"]\n"),
             Catch::StartsWith("sessions.toml:3: 'session.formats': unknown format 'epub'"));
}
