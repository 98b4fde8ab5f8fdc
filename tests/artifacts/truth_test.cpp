// The truth file: written and read back the same, and strict about what it reads.
#include "artifacts/truth.h"

#include <catch2/catch.hpp>

#include "core/error.h"

using namespace gamecomic;

namespace {

std::string wrapped(const std::string& players) {
  return "<?xml version=\"1.0\"?>\n<truth format=\"gamecomic-truth\" version=\"1\" "
         "tickrate=\"35\">\n" +
         players + "</truth>\n";
}

}  // namespace

TEST_CASE("a truth file reads back as it was written") {
  Truth truth;
  truth.players["blue"] = {};
  truth.players["green"] = {{10, "green", "conversation", "blue", "Say \"cheese\" & <smile>"},
                            {70, "green", "kill", "m4", "imp"},
                            {90, "green", "powerup", "i7", "invulnerability"}};
  const std::string text = formatTruth(truth);
  const Truth back = parseTruth(text, "truth.xml");
  CHECK(back.tickrate == 35);
  CHECK(back.players == truth.players);
  CHECK(formatTruth(back) == text);
}

TEST_CASE("a bad truth file is refused at its line") {
  CHECK_THROWS_WITH(
      parseTruth(wrapped("<player id=\"g\">\n<beat tick=\"5\" kind=\"frag\"/>\n</player>\n"),
                 "t.xml"),
      Catch::Contains("t.xml:4:") && Catch::Contains("one of kill, death, powerup, conversation"));
  CHECK_THROWS_WITH(parseTruth(wrapped("<player id=\"g\">\n<beat tick=\"9\" kind=\"kill\"/>\n"
                                       "<beat tick=\"5\" kind=\"kill\"/>\n</player>\n"),
                               "t.xml"),
                    Catch::Contains("t.xml:5:") && Catch::Contains("tick 5 comes after tick 9"));
  CHECK_THROWS_WITH(parseTruth(wrapped("<player id=\"g\" colour=\"red\"/>\n"), "t.xml"),
                    Catch::Contains("t.xml:3:") && Catch::Contains("unknown attribute 'colour'"));
  CHECK_THROWS_WITH(parseTruth(wrapped("<beat tick=\"1\" kind=\"kill\"/>\n"), "t.xml"),
                    Catch::Contains("t.xml:3:"));
  CHECK_THROWS_WITH(parseTruth(wrapped("<player id=\"g\"/>\n<player id=\"g\"/>\n"), "t.xml"),
                    Catch::Contains("t.xml:4:") && Catch::Contains("a second <player id=\"g\">"));
  CHECK_THROWS_WITH(parseTruth("<truth format=\"gamecomic-truth\" version=\"1\"", "t.xml"),
                    Catch::Contains("t.xml"));
  CHECK_THROWS_AS(parseTruth("", "t.xml"), InputError);
}
