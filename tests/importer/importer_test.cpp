// The importer end to end: freedoom2's own demos played in the engine built by ./run.sh build
// (build/libexec/gamecomic-doom), their logs checked against what the engine counted.
#include "importer/importer.h"

#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/atomic_file.h"
#include "importer/demo.h"
#include "importer/engine.h"
#include "importer/scripted_demo.h"
#include "log/reader.h"
#include "log/writer.h"
#include "support/test_paths.h"
#include "world/wad.h"

using gamecomic::Event;
using gamecomic::Session;
using gamecomic::Tick;
using gamecomic::testing::program;
using gamecomic::testing::runProgram;
using gamecomic::testing::scratchDir;
namespace importer = gamecomic::importer;
namespace world = gamecomic::world;

namespace {

// A demo lump of freedoom2.wad written out as a .lmp file, as a player would have it.
std::filesystem::path extractDemo(const std::string& lump, const std::filesystem::path& dir) {
  const world::Wad wad = world::Wad::open(world::kFreedoom2Path);
  const auto bytes = wad.bytes(lump);
  const std::filesystem::path path = dir / (lump + ".lmp");
  gamecomic::writeFileAtomically(path, std::string(bytes.begin(), bytes.end()));
  return path;
}

std::filesystem::path engine() { return importer::findEngine(program().parent_path()); }

std::string quoted(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

// Deaths of monsters that count toward a level's kills, as the log tells them: in a
// single-player game Doom credits the player with each (lost souls do not count).
int countedMonsterDeaths(const Session& session) {
  int deaths = 0;
  for (const Tick& tick : session.ticks) {
    for (const Event& event : tick.events) {
      const auto& victim = session.entities[static_cast<size_t>(event.a)];
      if (event.kind == "die" && victim.entityClass == "monster" && victim.kind != "lost soul")
        ++deaths;
    }
  }
  return deaths;
}

}  // namespace

TEST_CASE("each of Freedoom's demos imports, and its log's kills are the engine's") {
  const auto dir = scratchDir("importer-demos");
  // freedoom2's demos play MAP15, MAP10, MAP02 and MAP26; freedoom1's E1M4, E2M3, E3M3, E4M6.
  const struct {
    const char* wad;
    const char* lump;
    const char* map;
  } demos[] = {{world::kFreedoom2Path, "DEMO1", "MAP15"}, {world::kFreedoom2Path, "DEMO2", "MAP10"},
               {world::kFreedoom2Path, "DEMO3", "MAP02"}, {world::kFreedoom2Path, "DEMO4", "MAP26"},
               {world::kFreedoom1Path, "DEMO1", "E1M4"},  {world::kFreedoom1Path, "DEMO2", "E2M3"},
               {world::kFreedoom1Path, "DEMO3", "E3M3"},  {world::kFreedoom1Path, "DEMO4", "E4M6"}};
  for (const auto& [wadPath, lump, map] : demos) {
    INFO(wadPath << " " << lump);
    const world::Wad wad = world::Wad::open(wadPath);
    const auto bytes = wad.bytes(lump);
    const importer::Demo demo =
        importer::parseDemo(std::vector<uint8_t>(bytes.begin(), bytes.end()), lump);
    const importer::ImportResult result = importer::importDemo(
        demo, wad, wadPath, std::filesystem::path(wadPath).filename().string(), engine());
    CHECK(result.session.world.map == map);
    CHECK(result.ending == "demo");
    CHECK(result.tics == demo.tics);
    REQUIRE(result.engine.size() == 1);
    CHECK(result.engine[0].kills > 0);
    CHECK(result.logKills[0] == result.engine[0].kills);
    CHECK(countedMonsterDeaths(result.session) == result.engine[0].kills);
    CHECK(result.session.playerIds() == std::vector<std::string>{"green"});
  }
}

TEST_CASE("an imported demo's log validates, reads the same twice and makes a book") {
  const auto dir = scratchDir("importer-cli");
  const auto demo = extractDemo("DEMO1", dir);
  const auto log = dir / "demo1.xml", again = dir / "again.xml", truth = dir / "truth.xml";
  const auto imported =
      runProgram("import " + quoted(demo) + " --truth " + quoted(truth) + " -o " + quoted(log));
  INFO(imported.output);
  REQUIRE(imported.status == 0);
  CHECK(imported.output.find("MAP15 of freedoom2.wad, 1415 tics") != std::string::npos);
  CHECK(imported.output.find("kills: green 11 (the engine counted 11)") != std::string::npos);
  const auto validated = runProgram("validate " + quoted(log));
  CHECK(validated.status == 0);
  CHECK(validated.output.find("a valid session log") != std::string::npos);
  CHECK(validated.output.find("warning") == std::string::npos);
  for (const char* kind :
       {" die", " door", " enter", " hit", " kill", " lift", " pickup", " see", " shoot"})
    CHECK(validated.output.find(kind) != std::string::npos);
  const auto schema = gamecomic::testing::runCommand(
      "xmllint --noout --schema '" +
      (gamecomic::testing::sourceDir() / "docs/log-format.xsd").string() + "' " + quoted(log));
  INFO(schema.output);
  CHECK(schema.status == 0);

  // Same demo, same bytes.
  REQUIRE(runProgram("import " + quoted(demo) + " -o " + quoted(again)).status == 0);
  CHECK(gamecomic::readWholeFile(log) == gamecomic::readWholeFile(again));

  // The truth holds the player's kills and the death at the end.
  const std::string beats = gamecomic::readWholeFile(truth);
  CHECK(beats.find("kind=\"kill\" with=\"m13\" detail=\"shotgun guy\"") != std::string::npos);
  CHECK(beats.find("kind=\"death\" with=\"m46\" detail=\"imp\"") != std::string::npos);

  const auto book =
      runProgram("book " + quoted(log) + " --pov green --lod 2 -o " + quoted(dir / "books"));
  INFO(book.output);
  CHECK(book.status == 0);
  CHECK(std::filesystem::file_size(dir / "books/green-lod2/green-lod2.pdf") > 0);
}

TEST_CASE("import refuses bad demos with the demo's name, exit 1, and writes nothing") {
  const auto dir = scratchDir("importer-errors");
  const auto log = dir / "out.xml";
  const auto demo = extractDemo("DEMO1", dir);
  const std::string bytes = gamecomic::readWholeFile(demo);

  const auto missing = runProgram("import " + quoted(dir / "none.lmp") + " -o " + quoted(log));
  CHECK(missing.status == 1);
  CHECK(missing.output.find("none.lmp: no such demo file") != std::string::npos);

  const auto cut = dir / "cut.lmp";
  gamecomic::writeFileAtomically(cut, bytes.substr(0, bytes.size() / 2));
  const auto truncated = runProgram("import " + quoted(cut) + " -o " + quoted(log));
  CHECK(truncated.status == 1);
  CHECK(truncated.output.find("cut.lmp: truncated") != std::string::npos);

  const auto boom = dir / "boom.lmp";
  gamecomic::writeFileAtomically(boom, std::string(1, static_cast<char>(202)) + bytes.substr(1));
  const auto refused = runProgram("import " + quoted(boom) + " -o " + quoted(log));
  CHECK(refused.status == 1);
  CHECK(refused.output.find("boom.lmp: a demo of Boom (version 202)") != std::string::npos);

  // DEMO1 plays MAP15, which freedoom1.wad (episodes, not MAPxx) does not have.
  const auto other = runProgram("import " + quoted(demo) + " --wad " +
                                quoted(world::kFreedoom1Path) + " -o " + quoted(log));
  CHECK(other.status == 1);
  CHECK(other.output.find("DEMO1.lmp: the demo plays E1M15") != std::string::npos);

  const auto noWad = runProgram("import " + quoted(demo) + " --wad " + quoted(dir / "no.wad") +
                                " -o " + quoted(log));
  CHECK(noWad.status == 1);
  CHECK(noWad.output.find("no.wad") != std::string::npos);

  CHECK_FALSE(std::filesystem::exists(log));
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    CHECK(entry.path().extension() != ".tmp");
}

TEST_CASE("cooperative and deathmatch demos of up to four players import, frags as the engine's") {
  const auto dir = scratchDir("importer-multiplayer");
  const world::Wad wad = world::Wad::open(world::kFreedoom2Path);
  for (const auto& [players, deathmatch] : {std::pair{2, false}, std::pair{4, true}}) {
    INFO(players << " players, deathmatch " << deathmatch);
    const auto path = dir / fmt::format("{}p{}.lmp", players, deathmatch ? "dm" : "coop");
    gamecomic::writeFileAtomically(path,
                                   gamecomic::testing::scriptedDemo(players, deathmatch, 1400));
    const importer::Demo demo = importer::readDemo(path);
    const importer::ImportResult result =
        importer::importDemo(demo, wad, world::kFreedoom2Path, "freedoom2.wad", engine());
    const std::vector<std::string> all = {"green", "indigo", "brown", "red"};
    CHECK(result.session.playerIds() ==
          std::vector<std::string>(all.begin(), all.begin() + players));
    CHECK(result.session.entities[0].name == "Green");
    CHECK(result.session.entities[1].color == "indigo");
    REQUIRE(static_cast<int>(result.engine.size()) == players);
    for (int i = 0; i < players; ++i) CHECK(result.logKills[i] == result.engine[i].kills);

    // Each player's kills of other players in the log are the frags the engine counted.
    std::vector<int> frags(4, 0), logged(4, 0);
    for (int i = 0; i < players; ++i) {
      for (int j = 0; j < players; ++j)
        if (j != i) frags[i] += result.engine[i].frags[j];
    }
    for (const Tick& tick : result.session.ticks) {
      for (const Event& event : tick.events) {
        if (event.kind != "kill" || event.a == event.b || event.a >= players || event.b >= players)
          continue;
        ++logged[event.a];
      }
    }
    CHECK(logged == frags);
    if (!deathmatch) CHECK(frags[1] > 0);  // indigo shot green, who got up again

    // The log is one the strict reader takes.
    const auto log = dir / "log.xml";
    gamecomic::writeSessionFile(result.session, log);
    CHECK_NOTHROW(gamecomic::readSession(log));
  }
}

TEST_CASE("a single-player death that restarts the level ends the session there") {
  // DEMO2's input played twice over: the player dies near its end and, pressing on, starts
  // the level again.
  const auto dir = scratchDir("importer-restart");
  const std::string bytes = gamecomic::readWholeFile(extractDemo("DEMO2", dir));
  const std::string input = bytes.substr(13, bytes.size() - 14);
  const auto path = dir / "twice.lmp";
  gamecomic::writeFileAtomically(path, bytes.substr(0, 13) + input + input + bytes.back());
  const importer::Demo demo = importer::readDemo(path);
  const world::Wad wad = world::Wad::open(world::kFreedoom2Path);
  const importer::ImportResult result =
      importer::importDemo(demo, wad, world::kFreedoom2Path, "freedoom2.wad", engine());
  CHECK(result.ending == "restart");
  CHECK(result.tics > 4669);  // the death
  CHECK(result.tics < demo.tics);
  CHECK(result.session.lastTick() <= result.tics);
  CHECK(result.engine.empty());
}

TEST_CASE("import without its engine says how to build it") {
  const auto dir = scratchDir("importer-no-engine");
  const auto demo = extractDemo("DEMO1", dir);
  const auto result = gamecomic::testing::runCommand(
      "GAMECOMIC_ENGINE=" + (dir / "none").string() + " '" + program().string() + "' import " +
      quoted(demo) + " -o " + quoted(dir / "out.xml"));
  CHECK(result.status == 1);
  CHECK(result.output.find("GAMECOMIC_ENGINE names no program that can be run") !=
        std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "out.xml"));
}
