// Gaussian smoothing, scene cuts and quantiles.
#include "scener/series.h"

#include <catch2/catch.hpp>
#include <numeric>

using namespace gamecomic::scener;

TEST_CASE("a Gaussian keeps a constant series constant, ends included") {
  const std::vector<double> constant(500, 2.5);
  for (const double value : gaussianSmooth(constant, 35)) CHECK(value == Approx(2.5));
}

TEST_CASE("a Gaussian smooths a spike into a bell of the same area") {
  std::vector<double> spike(1001, 0);
  spike[500] = 10;
  const std::vector<double> bell = gaussianSmooth(spike, 20);
  CHECK(std::accumulate(bell.begin(), bell.end(), 0.0) == Approx(10).epsilon(1e-3));
  CHECK(bell[500] == Approx(10 / (20 * std::sqrt(2 * M_PI))).epsilon(1e-2));
  CHECK(bell[480] < bell[500]);
  CHECK(bell[480] == Approx(bell[520]));
  CHECK(bell[500 - 61] == 0);  // local support: 3 sigma
}

TEST_CASE("scenes begin where h rises to the granularity and end where it falls below it") {
  //                            0  1  2    3  4   5  6  7  8  9  10 11
  const std::vector<double> h = {3, 3, 0.2, -1, 0.1, 3, 3, 0, 0, 0, 3, 3};
  CHECK(cutScenes(h, 0.5) == std::vector<int>{2, 5, 7, 10});
  CHECK(cutScenes(h, -2).empty());                          // one scene
  CHECK(cutScenes(h, 3.5).empty());                         // no scene at all
  CHECK(cutScenes(h, 3) == std::vector<int>{2, 5, 7, 10});  // at the granularity is in a scene
}

TEST_CASE("a story that starts or ends quiet starts or ends between scenes") {
  const std::vector<double> h = {0, 0, 3, 3, 0.1, 3, 0, 0};
  CHECK(cutScenes(h, 0.5) == std::vector<int>{2, 4, 5, 6});
}

TEST_CASE("a quantile is an element at its rank") {
  CHECK(quantile({5, 1, 4, 2, 3}, 0.5) == 3);
  CHECK(quantile({5, 1, 4, 2, 3}, 1) == 5);
  CHECK(quantile({5, 1, 4, 2, 3}, 0) == 1);
  CHECK(quantile({}, 0.5) == 0);
}

TEST_CASE("series values are rounded to a step that reads back the same") {
  CHECK(roundToStep(0.123456) == 0.1235);
  CHECK(roundToStep(-0.00001) == 0);
  CHECK_FALSE(std::signbit(roundToStep(-0.00001)));
}
