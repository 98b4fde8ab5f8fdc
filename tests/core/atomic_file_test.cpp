#include "core/atomic_file.h"

#include <catch2/catch.hpp>

#include "core/error.h"
#include "support/test_paths.h"

using namespace gamecomic;
namespace fs = std::filesystem;

TEST_CASE("a committed file appears whole under its name and no temporary file is left") {
  const auto dir = testing::scratchDir("atomic-commit");
  writeFileAtomically(dir / "out.txt", "hello");
  CHECK(readWholeFile(dir / "out.txt") == "hello");
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
}

TEST_CASE("a writer abandoned midway leaves nothing under the final name") {
  const auto dir = testing::scratchDir("atomic-abandon");
  try {
    AtomicFile file(dir / "out.txt");
    file.stream() << "half";
    throw std::runtime_error("the stage failed");
  } catch (const std::runtime_error&) {
  }
  CHECK_FALSE(fs::exists(dir / "out.txt"));
  CHECK(fs::is_empty(dir));
}

TEST_CASE("reading a missing file is an input error naming it") {
  CHECK_THROWS_WITH(readWholeFile("/nonexistent/session.xml"),
                    "/nonexistent/session.xml: cannot open file");
}

TEST_CASE("a file that cannot be written is an input error naming it and why") {
  const auto target = testing::scratchDir("atomic-unwritable") / "no-such-folder" / "out.xml";
  try {
    writeFileAtomically(target, "text");
    FAIL("written");
  } catch (const InputError& error) {
    CHECK(error.loc().file == target.string());
    CHECK_THAT(error.message(), Catch::Contains("cannot be written") &&
                                    Catch::Contains("No such file or directory"));
  }
  CHECK_FALSE(std::filesystem::exists(target.parent_path()));
}
