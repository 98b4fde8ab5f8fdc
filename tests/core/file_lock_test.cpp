#include "core/file_lock.h"

#include <catch2/catch.hpp>
#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "support/test_paths.h"

using namespace gamecomic;
namespace fs = std::filesystem;

TEST_CASE("a lock file planted as a link to another file is refused and the file is kept") {
  const auto dir = testing::scratchDir("lock-link");
  std::ofstream(dir / "victim") << "kept";
  fs::create_directories(dir / "o");
  fs::create_symlink("../victim", dir / "o" / ".gamecomic.lock");
  CHECK_THROWS_WITH(FileLock(dir / "o" / ".gamecomic.lock"),
                    Catch::Contains(".gamecomic.lock: is a symbolic link"));
  CHECK(readWholeFile(dir / "victim") == "kept");
}

TEST_CASE("a lock held is let go and its file removed") {
  const auto dir = testing::scratchDir("lock-held");
  {
    const FileLock lock(dir / "a.lock");
    CHECK(lock.held());
    CHECK_FALSE(FileLock(dir / "a.lock").held());
  }
  CHECK_FALSE(fs::exists(dir / "a.lock"));
}
