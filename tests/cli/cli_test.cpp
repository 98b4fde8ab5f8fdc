// The program's frame: help, version, exit statuses and messages.
#include <sys/resource.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/atomic_file.h"
#include "support/test_paths.h"

using gamecomic::testing::runProgram;
using gamecomic::testing::sourceDir;

TEST_CASE("the help flag lists the working subcommands and exits 0") {
  const auto result = runProgram("--help");
  CHECK(result.status == 0);
  CHECK(result.output.find("validate") != std::string::npos);
}

TEST_CASE("the version flag prints the version") {
  const auto result = runProgram("--version");
  CHECK(result.status == 0);
  CHECK(result.output.rfind("gamecomic ", 0) == 0);
}

TEST_CASE("an unknown subcommand or no subcommand is bad usage, exit 2") {
  CHECK(runProgram("frobnicate").status == 2);
  CHECK(runProgram("").status == 2);
  CHECK(runProgram("validate").status == 2);
}

TEST_CASE("validate summarizes the sample log") {
  const auto result =
      runProgram("validate '" + (sourceDir() / "samples/logs/courtyard.xml").string() + "'");
  CHECK(result.status == 0);
  CHECK(result.output.find("a valid session log") != std::string::npos);
  CHECK(result.output.find("350 ticks at 35 a second, 10.0 s") != std::string::npos);
  CHECK(result.output.find("2 player") != std::string::npos);
  CHECK(result.output.find("4 say") != std::string::npos);
}

TEST_CASE("validate refuses a bad log with file:line and exit 1") {
  const auto dir = gamecomic::testing::scratchDir("cli-validate");
  const auto bad = dir / "bad.xml";
  FILE* file = std::fopen(bad.c_str(), "w");
  std::fputs(
      "<gamelog format=\"gamecomic-log\" version=\"1\">\n<world engine=\"doom\" wad=\"w\" "
      "map=\"M\"/>\n"
      "<tick t=\"x\"/>\n</gamelog>\n",
      file);
  std::fclose(file);
  const auto result = runProgram("validate '" + bad.string() + "'");
  CHECK(result.status == 1);
  CHECK(result.output.find(bad.string() + ":3: attribute 't' of <tick>") != std::string::npos);
}

TEST_CASE("validate of a missing file is bad input, exit 1") {
  const auto result = runProgram("validate /nonexistent/session.xml");
  CHECK(result.status == 1);
  CHECK(result.output.find("/nonexistent/session.xml: cannot open file") != std::string::npos);
}

TEST_CASE("simulate refuses an unknown map, listing the maps of the WAD") {
  const auto dir = gamecomic::testing::scratchDir("cli-simulate-map");
  const auto result =
      runProgram("simulate --map MAP99 --seconds 2 -o '" + (dir / "s.xml").string() + "'");
  CHECK(result.status == 1);
  CHECK(result.output.find("the map 'MAP99' is not in freedoom2.wad") != std::string::npos);
  CHECK(result.output.find("MAP01, MAP02") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "s.xml"));
}

TEST_CASE("simulate writes the same log twice for the same seed, and a valid one") {
  const auto dir = gamecomic::testing::scratchDir("cli-simulate-twice");
  for (const char* name : {"a.xml", "b.xml"}) {
    const auto result = runProgram("simulate --map MAP01 --seconds 15 --seed 4 --truth '" +
                                   (dir / (std::string(name) + ".truth")).string() + "' -o '" +
                                   (dir / name).string() + "'");
    REQUIRE(result.status == 0);
  }
  std::ifstream a(dir / "a.xml"), b(dir / "b.xml");
  const std::string first((std::istreambuf_iterator<char>(a)), {}),
      second((std::istreambuf_iterator<char>(b)), {});
  CHECK(first == second);
  CHECK(runProgram("validate '" + (dir / "a.xml").string() + "'").status == 0);
  const std::string truth = gamecomic::readWholeFile(dir / "a.xml.truth");
  CHECK(truth.find("<truth format=\"gamecomic-truth\"") != std::string::npos);
  CHECK(truth.find("<player id=\"green\"") != std::string::npos);
}

TEST_CASE("simulate with a truth file it cannot write writes no log either and says why") {
  const auto dir = gamecomic::testing::scratchDir("cli-simulate-unwritable");
  const auto result =
      runProgram("simulate --map MAP01 --seconds 5 --truth '" +
                 (dir / "missing" / "t.xml").string() + "' -o '" + (dir / "s.xml").string() + "'");
  CHECK(result.status == 1);
  CHECK(result.output.find("t.xml: cannot be written (No such file or directory)") !=
        std::string::npos);
  CHECK(std::filesystem::is_empty(dir));
}

TEST_CASE("simulate refuses options that do not fit together") {
  const auto result =
      runProgram("simulate --scenario '" + (sourceDir() / "samples/scenarios/demo.toml").string() +
                 "' --map MAP02 -o never.xml");
  CHECK(result.status == 2);
  CHECK(result.output.find("--map cannot be given with --scenario") != std::string::npos);
}

TEST_CASE(
    "the stages run one by one from a simulated session to a published book, in the focus style") {
  const auto dir = gamecomic::testing::scratchDir("cli-stages");
  const std::string d = "'" + dir.string() + "/";
  REQUIRE(runProgram("simulate --map MAP01 --seconds 25 --seed 2 -o " + d + "s.xml'").status == 0);
  REQUIRE(
      runProgram("scene " + d + "s.xml' --pov green --no-cache -o " + d + "scened.xml'").status ==
      0);
  REQUIRE(runProgram("direct " + d + "scened.xml' --lod 4 -o " + d + "directing.xml'").status == 0);
  const auto rendered =
      runProgram("render " + d + "directing.xml' --style focus --jobs 2 -o " + d + "panels'");
  REQUIRE(rendered.status == 0);
  std::ifstream panels(dir / "panels/panels.xml");
  const std::string xml((std::istreambuf_iterator<char>(panels)), {});
  CHECK(xml.find("style=\"focus\"") != std::string::npos);
  CHECK(std::filesystem::exists(dir / "panels/s01-f001.png"));
  REQUIRE(runProgram("layout " + d + "panels' -o " + d + "book.xml'").status == 0);
  REQUIRE(runProgram("publish " + d + "book.xml' --formats pdf,cbz -o " + d + "out'").status == 0);
  CHECK(std::filesystem::exists(dir / "out/green-lod4/green-lod4.pdf"));
}

TEST_CASE("render refuses a directing script that is not there, exit 1, nothing written") {
  const auto dir = gamecomic::testing::scratchDir("cli-render-missing");
  const auto result = runProgram("render '" + (dir / "none.xml").string() + "' -o '" +
                                 (dir / "panels").string() + "'");
  CHECK(result.status == 1);
  CHECK(result.output.find("none.xml: cannot open file") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "panels"));
}

TEST_CASE(
    "a one-hour session of four players and every monster is simulated and told in bounded "
    "memory") {
  const auto dir = gamecomic::testing::scratchDir("cli-one-hour");
  const std::string log = "'" + (dir / "hour.xml").string() + "'";
  REQUIRE(
      runProgram("simulate --map MAP01 --players green,blue,brown,red --seconds 3600 --seed 9 -o " +
                 log)
          .status == 0);
  CHECK(std::filesystem::file_size(dir / "hour.xml") > 10'000'000);
  const auto made = runProgram("book " + log + " --pov green --lod 1 --formats pdf -o '" +
                               (dir / "book").string() + "'");
  INFO(made.output);
  REQUIRE(made.status == 0);
  CHECK(std::filesystem::exists(dir / "book/green-lod1/green-lod1.pdf"));
  // The largest of the programs this test ran (the children it waited for, and theirs).
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
#ifndef __SANITIZE_ADDRESS__  // AddressSanitizer's shadow memory and quarantine are not the
                              // program's
  CHECK(usage.ru_maxrss < 1536L * 1024);  // kilobytes: the 1.5 GB the whole book may take
#endif
}

TEST_CASE("player ids that look like paths make folders inside -o, each its own") {
  const auto dir = gamecomic::testing::scratchDir("cli-hostile-ids");
  std::string log =
      gamecomic::readWholeFile(gamecomic::testing::sourceDir() / "samples/logs/courtyard.xml");
  // green becomes "../../g.x", blue "a_b" beside it: ids that once escaped -o or collided (their
  // colours stay green and blue).
  for (const auto& [from, to] :
       {std::pair{"=\"green\"", "=\"../../g.x\""}, std::pair{"=\"blue\"", "=\"a_b\""}}) {
    for (size_t at = log.find(from); at != std::string::npos; at = log.find(from, at + 1))
      log.replace(at, std::string(from).size(), to);
  }
  for (const auto& [from, to] : {std::pair{"color=\"../../g.x\"", "color=\"green\""},
                                 std::pair{"color=\"a_b\"", "color=\"blue\""}})
    log.replace(log.find(from), std::string(from).size(), to);
  std::ofstream(dir / "hostile.xml") << log;
  std::filesystem::create_directories(dir / "deep/er");
  const auto made =
      runProgram("book '" + (dir / "hostile.xml").string() +
                 "' --wad /usr/share/games/doom/freedoom2.wad --pov '../../g.x,a_b,a_b' " +
                 "--lod 1,1 --formats html -o '" + (dir / "deep/er/out").string() + "'");
  INFO(made.output);
  REQUIRE(made.status == 0);
  // Nothing outside -o; one book a player, in folders of their own.
  CHECK_FALSE(std::filesystem::exists(dir / "deep/stages"));
  CHECK_FALSE(std::filesystem::exists(dir / "g.x"));
  CHECK(std::filesystem::exists(dir / "deep/er/out/stages/_2E_2E_2F_2E_2E_2Fg_2Ex-lod1/book.xml"));
  CHECK(std::filesystem::exists(dir / "deep/er/out/_2E_2E_2F_2E_2E_2Fg_2Ex-lod1"));
  CHECK(std::filesystem::exists(dir / "deep/er/out/a_5Fb-lod1"));
  int books = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "deep/er/out"))
    books += entry.is_directory() && entry.path().filename().string().ends_with("-lod1");
  CHECK(books == 2);
}

TEST_CASE("a message that quotes what it was given writes its control characters out") {
  const auto dir = gamecomic::testing::scratchDir("cli-terminal");
  const std::string log = (gamecomic::testing::sourceDir() / "samples/logs/courtyard.xml").string();
  // A point of view whose name would clear the screen.
  const auto made = runProgram("book '" + log + "' --pov \"$(printf '\\033[2Jx')\" -o '" +
                               (dir / "out").string() + "'");
  INFO(made.output);
  CHECK(made.status == 1);
  CHECK(made.output.find('\x1b') == std::string::npos);
  CHECK(made.output.find("'\\x1B[2Jx'") != std::string::npos);
}

TEST_CASE(
    "batch takes its shard from a Slurm array task, exits 1 for a bad log, and gallery lists") {
  namespace fs = std::filesystem;
  const fs::path dir = gamecomic::testing::scratchDir("cli-batch");
  const std::string log = gamecomic::readWholeFile(sourceDir() / "samples/logs/courtyard.xml");
  std::ofstream(dir / "good.xml") << log;
  std::ofstream(dir / "broken.xml") << log.substr(0, log.size() / 2);
  std::ofstream(dir / "sessions.toml")
      << "[[session]]\nlog = \"broken.xml\"\nlod = [1]\nformats = [\"html\"]\n"
         "[[session]]\nlog = \"good.xml\"\nlod = [1]\npov = [\"green\"]\nformats = [\"html\"]\n";
  const std::string batch =
      "batch '" + (dir / "sessions.toml").string() + "' -o '" + (dir / "out").string() + "'";
  // Task 1 of an array of two is shard 2/2: the good log alone.
  ::setenv("SLURM_ARRAY_TASK_ID", "1", 1);
  ::setenv("SLURM_ARRAY_TASK_MIN", "0", 1);
  ::setenv("SLURM_ARRAY_TASK_COUNT", "2", 1);
  const auto second = runProgram(batch);
  for (const char* name : {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_MIN", "SLURM_ARRAY_TASK_COUNT"})
    ::unsetenv(name);
  INFO(second.output);
  CHECK(second.status == 0);
  CHECK_THAT(second.output, Catch::Contains("shard 2/2 (Slurm array task 1), 1 of 2 sessions"));
  CHECK_THAT(second.output, Catch::Contains("good: made, 1 book of"));
  // The whole batch: the good one is done already, the broken one fails with its line.
  const auto whole = runProgram(batch);
  INFO(whole.output);
  CHECK(whole.status == 1);
  CHECK_THAT(whole.output, Catch::Contains("good: already done"));
  CHECK_THAT(whole.output, Catch::Contains("broken (") && Catch::Contains("broken.xml:"));
  CHECK_THAT(whole.output, Catch::Contains("1 of 2 sessions of shard 1/1 have no books yet"));
  CHECK(runProgram(batch + " --shard 3/2").status == 2);
  CHECK(runProgram(batch + " --shard 1/2 --shards 3").status == 2);
  // An empty shard or no shards at all is a mistake, not the whole batch.
  CHECK_THAT(runProgram(batch + " --shard ''").output, Catch::Contains("--shard: '' is not I/N"));
  const auto none = runProgram(batch + " --shards 0");
  CHECK(none.status == 2);
  CHECK_THAT(none.output, Catch::Contains("--shards: 0 shards make no sense"));
  const auto library = runProgram("gallery '" + (dir / "out").string() + "'");
  CHECK(library.status == 0);
  CHECK_THAT(library.output, Catch::Contains("1 session, 1 book:"));
  CHECK(fs::is_regular_file(dir / "out/index.html"));
}

TEST_CASE("numbers on the command line are range-checked: no nan, no negative count, no wrap") {
  const std::string log = "'" + (sourceDir() / "samples/logs/courtyard.xml").string() + "'";
  for (const std::string& arguments :
       std::vector<std::string>{"scene " + log + " --pov green --granularity nan -o unused.xml",
                                "book " + log + " --seed -1 -o unused",
                                "book " + log + " --seed 18446744073709551616 -o unused",
                                std::string("render /nonexistent.xml --jobs -3 -o unused"),
                                "direct /nonexistent.xml --threshold inf -o unused.xml"}) {
    INFO(arguments);
    const auto result = runProgram(arguments);
    CHECK(result.status == 2);
  }
}

TEST_CASE("a book stopped by SIGTERM leaves no lock, no temporary file, no folder being made") {
  namespace fs = std::filesystem;
  const fs::path dir = gamecomic::testing::scratchDir("cli-sigterm");
  const fs::path out = dir / "out";
  // SIGTERM once the run has begun writing its stages, then its exit status.
  const auto run = gamecomic::testing::runCommand(
      "( '" + gamecomic::testing::program().string() + "' book '" +
      (sourceDir() / "samples/logs/courtyard.xml").string() + "' --lod 1,2,3,4 -o '" +
      out.string() + "' & pid=$!; while [ ! -e '" + (out / "stages").string() +
      "' ]; do sleep 0.05; done; kill -TERM $pid; wait $pid; echo \"status $?\" )");
  INFO(run.output);
  CHECK_THAT(run.output, Catch::Contains("stopped by SIGTERM") && Catch::Contains("status 143"));
  CHECK_FALSE(fs::exists(out / ".gamecomic.lock"));
  CHECK_FALSE(fs::exists(out / ".incoming"));
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    INFO(entry.path().string());
    CHECK(entry.path().filename().string().find(".tmp.") == std::string::npos);
  }
}
