#include "core/atomic_file.h"

#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <fstream>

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
                    "/nonexistent/session.xml: cannot open file (No such file or directory)");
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

TEST_CASE("temporary files that a killed process left are removed at the next write there") {
  const auto dir = gamecomic::testing::scratchDir("atomic-leftovers");
  // The form of this machine's temporary names, from one of them.
  std::string probe;
  fs::create_directories(dir / "elsewhere");
  {
    const gamecomic::AtomicFile file(dir / "elsewhere" / "probe");
    probe = file.tempPath().filename().string();
  }
  const std::string prefix = probe.substr(0, probe.rfind('.', probe.rfind('.') - 1) + 1);
  // A process that has ended, and one that runs (the test's parent).
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  const std::string dead =
      "session.xml" + prefix.substr(prefix.find(".tmp.")) + std::to_string(child) + ".0";
  const std::string alive =
      "session.xml" + prefix.substr(prefix.find(".tmp.")) + std::to_string(::getppid()) + ".0";
  const std::string otherHost = "session.xml.tmp.another-machine." + std::to_string(child) + ".0";
  for (const std::string& name : {dead, alive, otherHost}) std::ofstream(dir / name) << "half";
  gamecomic::writeFileAtomically(dir / "new.xml", "whole");
  CHECK_FALSE(std::filesystem::exists(dir / dead));
  CHECK(std::filesystem::exists(dir / alive));
  CHECK(std::filesystem::exists(dir / otherHost));
  CHECK(gamecomic::readWholeFile(dir / "new.xml") == "whole");
}

TEST_CASE("a device or a pipe is not read as a file") {
  CHECK_THROWS_WITH(gamecomic::readWholeFile("/dev/zero"),
                    Catch::Contains("is not a regular file"));
  CHECK_THROWS_WITH(gamecomic::readWholeFile("/nonexistent/file.xml"),
                    Catch::Contains("No such file or directory"));
}

TEST_CASE("a link planted under a guessable temporary name is never written through") {
  const auto dir = testing::scratchDir("atomic-planted");
  std::ofstream(dir / "victim") << "kept";
  // Links planted for this process's next temporaries, in the form the names once had.
  const std::string probe = [&] {
    const AtomicFile file(dir / "probe");
    return file.tempPath().filename().string();
  }();
  const std::string prefix =
      "x.xml" + probe.substr(probe.find(".tmp."), probe.rfind('.') + 1 - probe.find(".tmp."));
  for (int n = 0; n < 50; ++n)
    fs::create_symlink(dir / "victim", dir / (prefix + std::to_string(n)));
  writeFileAtomically(dir / "x.xml", "the log");
  CHECK(readWholeFile(dir / "victim") == "kept");
  CHECK(readWholeFile(dir / "x.xml") == "the log");
}

TEST_CASE("temporary names cannot be guessed and two of one target differ") {
  const auto dir = testing::scratchDir("atomic-names");
  const AtomicFile first(dir / "out.xml");
  const AtomicFile second(dir / "out.xml");
  const std::string name = first.tempPath().filename().string();
  const std::string tail = name.substr(name.rfind('.') + 1);
  CHECK(tail.size() == 16);
  CHECK(first.tempPath() != second.tempPath());
}
