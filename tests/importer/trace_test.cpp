// The engine's trace lines.
#include "importer/trace.h"

#include <catch2/catch.hpp>
#include <stdexcept>

using gamecomic::importer::parseTraceLine;

TEST_CASE("a trace line is a letter and its fields") {
  const auto record = parseTraceLine("N 6 2 9 SPOS 4194342", 12);
  CHECK(record.kind == 'N');
  CHECK(record.number(0) == 6);
  CHECK(record.word(3) == "SPOS");
  CHECK(record.number(4) == 4194342);
  CHECK(parseTraceLine("gctrace 1", 1).kind == 'H');
}

TEST_CASE("a trace line that is not one is an error naming its line") {
  CHECK_THROWS_WITH(parseTraceLine("M 1 x", 7).number(1),
                    "the engine's trace, line 7: 'x' is not a number");
  CHECK_THROWS_WITH(parseTraceLine("M 1", 8).number(3),
                    "the engine's trace, line 8: a 'M' record with 1 fields, not 4");
  CHECK_THROWS_AS(parseTraceLine("what 1", 9), std::runtime_error);
}
