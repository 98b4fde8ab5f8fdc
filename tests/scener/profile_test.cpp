// Scener profiles: the shipped defaults, partial profiles, and errors with their line.
#include "scener/profile.h"

#include <catch2/catch.hpp>

#include "core/error.h"
#include "support/test_paths.h"

using namespace gamecomic;
using namespace gamecomic::scener;

namespace {

std::string errorOf(const std::string& text) {
  try {
    parseProfile(text, "p.toml");
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("the sample default profile is the built-in profile") {
  Profile sample = loadProfile(testing::sourceDir() / "samples/profiles/default.toml");
  Profile builtIn = defaultProfile();
  sample.source = builtIn.source;
  CHECK(sample == builtIn);
}

TEST_CASE("a profile gives only what it changes") {
  const Profile profile = parseProfile(
      "[kinds]\nshoot = { weight = 7 }\nwave = { weight = 1, duration = 2 }\n"
      "[importance.entity]\ngreen = 3\n[scenes]\ngranularity = 1.5\n",
      "p.toml");
  CHECK(profile.kinds.at("shoot").weight == 7);
  CHECK(profile.kinds.at("shoot").targetWeight == 7);  // follows the weight given
  CHECK(profile.kinds.at("shoot").duration == defaultProfile().kinds.at("shoot").duration);
  CHECK(profile.kinds.at("hit") == defaultProfile().kinds.at("hit"));
  CHECK(profile.kinds.at("wave").duration == 2);
  CHECK(profile.entityImportance.at("green") == 3);
  CHECK(profile.granularity == 1.5);
  CHECK(profile.sceneSigma == defaultProfile().sceneSigma);
  CHECK(profile.source == "p.toml");
}

TEST_CASE("an unknown key in a profile is refused with its line and the nearest key") {
  CHECK(errorOf("[scenes]\nsigma = 2\ngranularty = 1\n") ==
        "p.toml:3: unknown key 'scenes.granularty' (did you mean 'granularity'?)");
  CHECK(errorOf("[kinds]\nshoot = { wieght = 2 }\n").rfind("p.toml:2: ", 0) == 0);
  CHECK(errorOf("[scenez]\n").rfind("p.toml:1: ", 0) == 0);
}

TEST_CASE("a negative Gaussian width is refused with its line") {
  CHECK(errorOf("[events]\n\nsigma = -1\n") ==
        "p.toml:3: 'events.sigma': must be between 0.01 and 600, not -1");
}

TEST_CASE("a weight that is not a number is refused with its line") {
  CHECK(errorOf("[kinds]\nhit = { weight = nan }\n")
            .rfind("p.toml:2: 'kinds.hit.weight': expected a finite number", 0) == 0);
  CHECK(errorOf("[proximity]\nweight = \"heavy\"\n") ==
        "p.toml:2: 'proximity.weight': expected a number");
  CHECK(errorOf("[kinds]\nhit = 3\n").rfind("p.toml:2: 'kinds.hit': expected a table", 0) == 0);
}

TEST_CASE("levels of detail whose quantiles do not decrease are refused") {
  CHECK(errorOf("[events]\nlevel1 = 0.9\nlevel2 = 0.95\n")
            .rfind("p.toml:3: 'events.level2': the quantile of level 2 must be below", 0) == 0);
}
