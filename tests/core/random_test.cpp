#include "core/random.h"

#include <catch2/catch.hpp>

using gamecomic::Rng;

TEST_CASE("the generator gives the same numbers for the same seed, pinned to known values") {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) REQUIRE(a.next() == b.next());
  // Pinned so that a change of algorithm, which would change every book, is noticed.
  Rng pinned(1);
  CHECK(pinned.next() == 0x790386bcu);
}

TEST_CASE("different seeds give different sequences") {
  Rng a(1), b(2);
  int same = 0;
  for (int i = 0; i < 32; ++i) same += a.next() == b.next();
  CHECK(same < 2);
}

TEST_CASE("uniform numbers stay in their range and cover it") {
  Rng rng(7);
  double lo = 10, hi = 0;
  for (int i = 0; i < 10000; ++i) {
    const double x = rng.uniform(1.2, 2.0);
    REQUIRE(x >= 1.2);
    REQUIRE(x < 2.0);
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  CHECK(lo < 1.21);
  CHECK(hi > 1.99);
  bool seen[5] = {};
  for (int i = 0; i < 1000; ++i) {
    const auto k = rng.uniformInt(0, 4);
    REQUIRE(k >= 0);
    REQUIRE(k <= 4);
    seen[k] = true;
  }
  for (bool s : seen) CHECK(s);
}
