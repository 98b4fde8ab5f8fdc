#include "core/text.h"

#include <catch2/catch.hpp>

using namespace gamecomic;

TEST_CASE("numbers parse only when the whole text is a finite number") {
  CHECK(parseFiniteNumber("12.5") == 12.5);
  CHECK(parseFiniteNumber("-3") == -3.0);
  CHECK(parseFiniteNumber("+4") == 4.0);
  CHECK_FALSE(parseFiniteNumber(""));
  CHECK_FALSE(parseFiniteNumber("12x"));
  CHECK_FALSE(parseFiniteNumber("nan"));
  CHECK_FALSE(parseFiniteNumber("inf"));
  CHECK_FALSE(parseFiniteNumber("1e999"));
  CHECK(parseInteger("35") == 35);
  CHECK_FALSE(parseInteger("3.5"));
  CHECK_FALSE(parseInteger("99999999999999999999"));
}

TEST_CASE("numbers are written in their shortest exact form") {
  CHECK(formatNumber(12) == "12");
  CHECK(formatNumber(0.1) == "0.1");
  CHECK(formatNumber(-0.0) == "0");
  CHECK(formatNumber(-192.25) == "-192.25");
  CHECK(formatNumber(100000) == "100000");  // a tick an hour into a session, not "1e+05"
  CHECK(formatNumber(126000) == "126000");
  CHECK(formatNumber(-2.5e6) == "-2500000");
  CHECK(parseFiniteNumber(formatNumber(1e-9)) == 1e-9);
  CHECK(parseFiniteNumber(formatNumber(3e20)) == 3e20);
  const double third = 1.0 / 3.0;
  CHECK(parseFiniteNumber(formatNumber(third)) == third);
}

TEST_CASE("a misspelt name gets the nearest known name as a suggestion") {
  const std::vector<std::string> known = {"granularity", "radius", "weights"};
  CHECK(nearestName("granularty", known) == "granularity");
  CHECK(didYouMean("raduis", known) == " (did you mean 'radius'?)");
  CHECK(didYouMean("zzzzzzzzzz", known).empty());
}

TEST_CASE("text quoted on a terminal has its control characters written out") {
  CHECK(gamecomic::terminalSafe("plain words, tabs\tand lines\n") ==
        "plain words, tabs\tand lines\n");
  CHECK(gamecomic::terminalSafe("\x1b]0;owned\x07\x1b[2J") == "\\x1B]0;owned\\x07\\x1B[2J");
  CHECK(gamecomic::terminalSafe("back\rspace\x7f") == "back\\x0Dspace\\x7F");
  CHECK(gamecomic::terminalSafe("c1 \xc2\x9b"
                                "2J, but \xc3\xa9 stays") == "c1 \\u009B2J, but \xc3\xa9 stays");
}

TEST_CASE("a name made from an id has no separator, no dot, and is the id's alone") {
  CHECK(gamecomic::fileNameFor("green") == "green");
  CHECK(gamecomic::fileNameFor("red-team") == "red-team");
  CHECK(gamecomic::fileNameFor("../../x") == "_2E_2E_2F_2E_2E_2Fx");
  CHECK(gamecomic::fileNameFor("/abs") == "_2Fabs");
  CHECK(gamecomic::fileNameFor("") == "_");
  CHECK(gamecomic::fileNameFor("a.b") != gamecomic::fileNameFor("a_b"));
  CHECK(gamecomic::fileNameFor("\xc3\xa9") != gamecomic::fileNameFor("\xc3\xa8"));
  for (const char* id : {"a b", "a\nb", "..", "a/b", "a\\b"}) {
    const std::string name = gamecomic::fileNameFor(id);
    CHECK(name.find_first_of("./\\ \n") == std::string::npos);
  }
}

TEST_CASE("a name made from a long id stays short, whole escapes and distinct") {
  std::string cjk;
  for (int i = 0; i < 11; ++i) cjk += "\xe6\xbc\xa2";  // 11 CJK characters, 33 bytes
  std::string cyrillic;
  for (int i = 0; i < 90; ++i) cyrillic += "\xd0\x96";
  for (const std::string& id : {cjk, cyrillic, std::string(300, 'a')}) {
    const std::string name = gamecomic::fileNameFor(id);
    INFO(name);
    CHECK(name.size() <= 80);
    CHECK(name.size() + std::string("-lod4").size() <= 100);  // a book id
    const std::string kept = name.substr(0, name.size() - 17);
    const size_t lastEscape = kept.rfind('_');  // no escape cut in two
    CHECK((lastEscape == std::string::npos || lastEscape + 3 <= kept.size()));
  }
  CHECK(gamecomic::fileNameFor(cyrillic) != gamecomic::fileNameFor(cyrillic + "\xd0\x96"));
  CHECK(gamecomic::fileNameFor("green") == "green");  // short names as they were
}

TEST_CASE("text an XML document cannot hold is named") {
  CHECK(gamecomic::textProblem("plain, caf\xc3\xa9, \xf0\x9f\x98\x80, tab\t") == "");
  CHECK(gamecomic::textProblem("a\x01") == "the control character U+0001");
  CHECK(gamecomic::textProblem("\xff") == "bytes that are not UTF-8");
  CHECK(gamecomic::textProblem("\xe2\x82") == "bytes that are not UTF-8");          // cut short
  CHECK(gamecomic::textProblem("\xe0\x80\xaf") == "bytes that are not UTF-8");      // overlong
  CHECK(gamecomic::textProblem("\xf4\x90\x80\x80") == "bytes that are not UTF-8");  // > U+10FFFF
}

TEST_CASE("a name of the other direction is isolated inside other text, others are unchanged") {
  CHECK(bidiIsolated("Green") == "Green");
  CHECK(bidiIsolated("Zoë") == "Zoë");
  CHECK(bidiIsolated("\u063a\u0631\u064a\u0646") == "\u2068\u063a\u0631\u064a\u0646\u2069");
  CHECK(bidiIsolated("team \u05d0") == "\u2068team \u05d0\u2069");
  CHECK(bidiIsolated("").empty());
}
