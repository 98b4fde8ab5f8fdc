#include "core/strict_toml.h"

#include <catch2/catch.hpp>

using namespace gamecomic;

namespace {

std::string errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("values are read with their types and defaults") {
  const auto doc =
      TomlDocument::parse("radius = 256\nname = \"x\"\n[weights]\nshoot = 2.5\n", "p.toml");
  StrictTable root = doc.root();
  CHECK(root.number("radius", 0) == 256);
  CHECK(root.number("missing", 7) == 7);
  CHECK(root.string("name", "") == "x");
  auto weights = root.table("weights");
  REQUIRE(weights);
  CHECK(weights->keys() == std::vector<std::string>{"shoot"});
  CHECK(weights->number("shoot", 0) == 2.5);
  CHECK_NOTHROW(root.finish());
}

TEST_CASE("an unknown key is refused with its line and the nearest known key") {
  const auto doc = TomlDocument::parse("radius = 256\n\nraduis = 3\n", "p.toml");
  StrictTable root = doc.root();
  root.number("radius", 0);
  CHECK(errorOf([&] { root.finish(); }) ==
        "p.toml:3: unknown key 'raduis' (did you mean 'radius'?)");
}

TEST_CASE("a value of the wrong type or out of range is refused with its line") {
  const auto doc = TomlDocument::parse("a = \"wide\"\nb = -2\nc = nan\n", "s.toml");
  StrictTable root = doc.root();
  CHECK(errorOf([&] { root.number("a", 0); }) == "s.toml:1: 'a': expected a number");
  CHECK(errorOf([&] {
          root.number("b", 0, {0, 10});
        }) == "s.toml:2: 'b': must be between 0 and 10, not -2");
  CHECK(errorOf([&] { root.number("c", 0); }).find("s.toml:3: 'c': expected a finite number") == 0);
}

TEST_CASE("a TOML syntax error names its line") {
  CHECK(errorOf([] {
          TomlDocument::parse("a = 1\nb = = 2\n", "bad.toml");
        }).rfind("bad.toml:2: ", 0) == 0);
}

TEST_CASE("keys in nested tables are named with their dotted path") {
  const auto doc = TomlDocument::parse("[page]\nsize = \"a4\"\nmargn = 1\n", "st.toml");
  StrictTable root = doc.root();
  auto page = root.table("page");
  page->string("size", "");
  page->number("margin", 0);
  CHECK(errorOf([&] { page->finish(); }) ==
        "st.toml:3: unknown key 'page.margn' (did you mean 'margin'?)");
}
