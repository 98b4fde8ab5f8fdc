// The program's frame: help, version, exit statuses and messages.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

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
  const auto result = runProgram("validate '" + (sourceDir() / "samples/logs/courtyard.xml").string() + "'");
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
  std::fputs("<gamelog format=\"gamecomic-log\" version=\"1\">\n<world engine=\"doom\" wad=\"w\" map=\"M\"/>\n"
             "<tick t=\"x\"/>\n</gamelog>\n", file);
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
  const auto result = runProgram("simulate --map MAP99 --seconds 2 -o '" + (dir / "s.xml").string() + "'");
  CHECK(result.status == 1);
  CHECK(result.output.find("the map 'MAP99' is not in freedoom2.wad") != std::string::npos);
  CHECK(result.output.find("MAP01, MAP02") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "s.xml"));
}

TEST_CASE("simulate writes the same log twice for the same seed, and a valid one") {
  const auto dir = gamecomic::testing::scratchDir("cli-simulate-twice");
  for (const char* name : {"a.xml", "b.xml"}) {
    const auto result = runProgram("simulate --map MAP01 --seconds 15 --seed 4 --truth '" +
                                   (dir / (std::string(name) + ".json")).string() + "' -o '" + (dir / name).string() + "'");
    REQUIRE(result.status == 0);
  }
  std::ifstream a(dir / "a.xml"), b(dir / "b.xml");
  const std::string first((std::istreambuf_iterator<char>(a)), {}), second((std::istreambuf_iterator<char>(b)), {});
  CHECK(first == second);
  CHECK(runProgram("validate '" + (dir / "a.xml").string() + "'").status == 0);
  CHECK(std::filesystem::file_size(dir / "a.xml.json") > 20);
}

TEST_CASE("simulate refuses options that do not fit together") {
  const auto result = runProgram("simulate --scenario '" + (sourceDir() / "samples/scenarios/demo.toml").string() +
                                 "' --map MAP02 -o never.xml");
  CHECK(result.status == 2);
  CHECK(result.output.find("--map cannot be given with --scenario") != std::string::npos);
}
