#include <catch2/catch.hpp>

#include "core/text.h"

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
  const double third = 1.0 / 3.0;
  CHECK(parseFiniteNumber(formatNumber(third)) == third);
}

TEST_CASE("a misspelt name gets the nearest known name as a suggestion") {
  const std::vector<std::string> known = {"granularity", "radius", "weights"};
  CHECK(nearestName("granularty", known) == "granularity");
  CHECK(didYouMean("raduis", known) == " (did you mean 'radius'?)");
  CHECK(didYouMean("zzzzzzzzzz", known).empty());
}
