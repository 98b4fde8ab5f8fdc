// A batch of real sessions (copies of the sample log): one bad log among good ones, shards that
// together make the same bytes as the whole batch, finished sessions skipped, a session that
// another run holds, and the library over the shards.
#include "batch/batch.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <map>
#include <regex>

#include "batch/library.h"
#include "core/atomic_file.h"
#include "support/test_paths.h"

using namespace gamecomic;
using namespace gamecomic::batch;
namespace fs = std::filesystem;
using Status = SessionOutcome::Status;

namespace {

// Copies of the sample log under dir/logs, the first one `bad` with an attribute no log has;
// a manifest naming them, each for Green at level 1.
Manifest manifestOf(const fs::path& dir, const std::vector<std::string>& names,
                    const std::string& bad = "") {
  fs::create_directories(dir / "logs");
  const std::string log = readWholeFile(testing::sourceDir() / "samples/logs/courtyard.xml");
  std::string text;
  for (const std::string& name : names) {
    std::string content = log;
    if (name == bad) content.replace(content.find("tickrate="), 0, "speed=\"fast\" ");
    std::ofstream(dir / "logs" / (name + ".xml")) << content;
    text += "[[session]]\nlog = \"logs/" + name + ".xml\"\npov = [\"green\"]\nlod = [1]\n";
  }
  std::ofstream(dir / "sessions.toml") << text;
  return readManifest(dir / "sessions.toml");
}

BatchOptions optionsFor(const fs::path& output, int index = 0, int count = 1) {
  BatchOptions options;
  options.output = output;
  options.shard = Shard{index, count, "the test"};
  options.jobs = 2;
  return options;
}

// Every file under a folder with its bytes.
std::map<std::string, std::string> filesUnder(const fs::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (entry.is_regular_file())
      files[fs::relative(entry.path(), folder).generic_string()] = readWholeFile(entry.path());
  }
  return files;
}

// The error of the one session of a manifest that a batch into `output` fails.
std::string failureOf(const Manifest& manifest, const fs::path& output) {
  const BatchSummary summary = runBatch(manifest, optionsFor(output));
  REQUIRE(summary.sessions.size() == 1);
  CHECK(summary.sessions[0].status == Status::kFailed);
  return summary.sessions[0].error;
}

}  // namespace

TEST_CASE("a bad log fails its own session and the others are made") {
  const fs::path dir = testing::scratchDir("batch-bad-log");
  const Manifest manifest = manifestOf(dir, {"first", "broken", "third"}, "broken");
  const BatchSummary summary = runBatch(manifest, optionsFor(dir / "out"));
  REQUIRE(summary.sessions.size() == 3);
  CHECK(summary.sessions[0].status == Status::kMade);
  CHECK(summary.sessions[1].status == Status::kFailed);
  CHECK_THAT(summary.sessions[1].error,
             Catch::Contains("broken.xml:5:") && Catch::Contains("'speed'"));
  CHECK(summary.sessions[2].status == Status::kMade);
  CHECK(summary.sessions[2].books == 1);
  CHECK_FALSE(summary.allSucceeded());
  CHECK(fs::is_regular_file(dir / "out/first/books.xml"));
  CHECK(fs::is_regular_file(dir / "out/first" / kDoneMarker));
  CHECK(fs::is_regular_file(dir / "out/third/green-lod1/green-lod1.pdf"));
  CHECK_FALSE(fs::exists(dir / "out/broken"));
  CHECK_FALSE(fs::exists(dir / "out/.broken.partial"));
  // A missing log is that session's failure too.
  fs::remove(dir / "logs/third.xml");
  fs::remove_all(dir / "out/third");
  const BatchSummary again = runBatch(manifest, optionsFor(dir / "out"));
  CHECK(again.sessions[0].status == Status::kSkipped);
  CHECK(again.sessions[2].status == Status::kFailed);
  CHECK_THAT(again.sessions[2].error, Catch::Contains("third.xml"));
}

TEST_CASE("two shards make the same bytes as the whole batch, and a finished batch is skipped") {
  const fs::path dir = testing::scratchDir("batch-shards");
  const Manifest manifest = manifestOf(dir, {"one", "two", "three"});
  const BatchSummary whole = runBatch(manifest, optionsFor(dir / "whole"));
  CHECK(whole.allSucceeded());
  CHECK(whole.count(Status::kMade) == 3);
  const BatchSummary first = runBatch(manifest, optionsFor(dir / "sharded", 0, 2));
  const BatchSummary second = runBatch(manifest, optionsFor(dir / "sharded", 1, 2));
  REQUIRE(first.sessions.size() == 2);  // one and three
  REQUIRE(second.sessions.size() == 1);
  CHECK(second.sessions[0].folder == "two");
  const auto wholeFiles = filesUnder(dir / "whole");
  CHECK(wholeFiles.size() > 20);
  CHECK(filesUnder(dir / "sharded") == wholeFiles);

  // A rerun finds every session done and touches nothing.
  const auto before = fs::last_write_time(dir / "whole/two" / kDoneMarker);
  const BatchSummary rerun = runBatch(manifest, optionsFor(dir / "whole"));
  CHECK(rerun.count(Status::kSkipped) == 3);
  CHECK(fs::last_write_time(dir / "whole/two" / kDoneMarker) == before);

  // A changed log is made again, its folder replaced whole.
  std::ofstream(dir / "whole/two/green-lod1/stale.txt") << "from an older run";
  std::string log = readWholeFile(dir / "logs/two.xml");
  log.replace(log.find("Right behind you!"), 17, "Coming, coming.");
  std::ofstream(dir / "logs/two.xml") << log;
  const BatchSummary changed = runBatch(manifest, optionsFor(dir / "whole"));
  CHECK(changed.sessions[0].status == Status::kSkipped);
  CHECK(changed.sessions[1].status == Status::kMade);
  CHECK_FALSE(fs::exists(dir / "whole/two/green-lod1/stale.txt"));

  // A book's file deleted by hand: its session is made again.
  fs::remove(dir / "whole/three/green-lod1/green-lod1.pdf");
  const BatchSummary deleted = runBatch(manifest, optionsFor(dir / "whole"));
  CHECK(deleted.sessions[2].status == Status::kMade);
  CHECK(fs::exists(dir / "whole/three/green-lod1/green-lod1.pdf"));
}

TEST_CASE("a change to the style sheet a session's style extends makes it again") {
  const fs::path dir = testing::scratchDir("batch-extends");
  manifestOf(dir, {"one"});
  std::ofstream(dir / "parent.toml") << "extends = \"classic\"\n[panel]\nborder = \"1pt\"\n";
  std::ofstream(dir / "child.toml") << "extends = \"parent.toml\"\n";
  std::ofstream(dir / "sessions.toml")
      << "[[session]]\nlog = \"logs/one.xml\"\npov = [\"green\"]\nlod = [1]\n"
         "formats = [\"pdf\"]\nstyle-sheet = \"child.toml\"\n";
  const Manifest manifest = readManifest(dir / "sessions.toml");
  CHECK(runBatch(manifest, optionsFor(dir / "out")).sessions[0].status == Status::kMade);
  CHECK(runBatch(manifest, optionsFor(dir / "out")).sessions[0].status == Status::kSkipped);
  std::ofstream(dir / "parent.toml") << "extends = \"classic\"\n[panel]\nborder = \"3pt\"\n";
  CHECK(runBatch(manifest, optionsFor(dir / "out")).sessions[0].status == Status::kMade);
}

TEST_CASE("a session another run is making is left to it") {
  const fs::path dir = testing::scratchDir("batch-busy");
  const Manifest manifest = manifestOf(dir, {"held"});
  fs::create_directories(dir / "out/.locks");
  const fs::path lockPath = dir / "out/.locks/held.lock";
  const int fd = ::open(lockPath.c_str(), O_RDWR | O_CREAT, 0644);
  REQUIRE(fd >= 0);
  REQUIRE(::write(fd, "process 1 on elsewhere\n", 23) == 23);
  REQUIRE(::flock(fd, LOCK_EX | LOCK_NB) == 0);
  const BatchSummary summary = runBatch(manifest, optionsFor(dir / "out"));
  ::close(fd);
  REQUIRE(summary.sessions.size() == 1);
  CHECK(summary.sessions[0].status == Status::kBusy);
  CHECK_THAT(summary.sessions[0].error, Catch::Contains("process 1 on elsewhere"));
  CHECK_FALSE(summary.allSucceeded());
  CHECK_FALSE(fs::exists(dir / "out/held"));
}

TEST_CASE("a log kept inside its session's folder is refused, named, and kept") {
  const fs::path dir = testing::scratchDir("batch-input-inside");
  Manifest manifest = manifestOf(dir, {"s1"});
  fs::create_directories(dir / "out/s1");
  fs::rename(dir / "logs/s1.xml", dir / "out/s1/s1.xml");
  manifest.sessions[0].log = dir / "out/s1/s1.xml";
  CHECK_THAT(failureOf(manifest, dir / "out"),
             Catch::Contains("s1.xml: the session log lies inside") &&
                 Catch::Contains("which this run replaces whole"));
  CHECK(fs::exists(dir / "out/s1/s1.xml"));
}

TEST_CASE("a session's folder that batch did not make is kept and its session refused") {
  const fs::path dir = testing::scratchDir("batch-not-ours");
  const Manifest manifest = manifestOf(dir, {"s1"});
  fs::create_directories(dir / "out/s1");
  std::ofstream(dir / "out/s1/notes.txt") << "my notes";
  CHECK_THAT(failureOf(manifest, dir / "out"),
             Catch::Contains("s1: was not made by gamecomic batch"));
  CHECK(readWholeFile(dir / "out/s1/notes.txt") == "my notes");
}

TEST_CASE("a session's lock planted as a link is refused and the file it names kept") {
  const fs::path dir = testing::scratchDir("batch-lock-link");
  const Manifest manifest = manifestOf(dir, {"s1"});
  std::ofstream(dir / "victim") << "kept";
  fs::create_directories(dir / "out/.locks");
  fs::create_symlink("../../victim", dir / "out/.locks/s1.lock");
  CHECK_THAT(failureOf(manifest, dir / "out"), Catch::Contains("s1.lock: is a symbolic link"));
  CHECK(readWholeFile(dir / "victim") == "kept");
}

TEST_CASE("the library lists every session of every shard and links only to what exists") {
  const fs::path dir = testing::scratchDir("batch-library");
  const Manifest manifest = manifestOf(dir, {"alpha", "beta", "gamma"});
  runBatch(manifest, optionsFor(dir / "out", 0, 2));
  runBatch(manifest, optionsFor(dir / "out", 1, 2));
  fs::create_directories(dir / "out/unfinished");
  const LibrarySummary summary = writeLibrary(dir / "out");
  CHECK(summary.sessions == 3);
  CHECK(summary.books == 3);
  REQUIRE(summary.warnings.size() == 1);
  CHECK_THAT(summary.warnings[0], Catch::Contains("unfinished"));
  const std::string page = readWholeFile(dir / "out/index.html");
  for (const char* name : {"alpha", "beta", "gamma"})
    CHECK_THAT(page, Catch::Contains(std::string("href=\"") + name + "/index.html\""));
  CHECK_THAT(page, Catch::Contains("3 sessions, 3 books"));
  CHECK_THAT(page, Catch::Contains("MAP01"));
  int links = 0;
  const std::regex link("(?:href|src)=\"([^\"#]+)\"");
  for (auto it = std::sregex_iterator(page.begin(), page.end(), link); it != std::sregex_iterator();
       ++it, ++links) {
    INFO((*it)[1].str());
    CHECK(fs::exists(dir / "out" / (*it)[1].str()));
  }
  CHECK(links >= 9);
  // A folder named like a script is a relative link, percent-encoded.
  fs::rename(dir / "out/alpha", dir / "out/javascript:document.title='x';0");
  writeLibrary(dir / "out");
  const std::string scripted = readWholeFile(dir / "out/index.html");
  CHECK_THAT(scripted, !Catch::Contains("href=\"javascript:"));
  CHECK_THAT(scripted,
             Catch::Contains("href=\"javascript%3Adocument.title%3D%27x%27%3B0/index.html\""));
  // A session's own folder is not a library.
  CHECK_THROWS_AS(writeLibrary(dir / "out/alpha"), UsageError);
  // One broken record, a link in a loop and a link out cost only themselves.
  writeFileAtomically(dir / "out/beta/books.xml", "<books format=\"gamecomic-books\" vers");
  fs::create_directory_symlink("loop", dir / "out/loop");
  fs::create_directory_symlink(dir, dir / "out/elsewhere");
  const LibrarySummary kept = writeLibrary(dir / "out");
  CHECK(kept.sessions == 2);
  std::string said;
  for (const std::string& warning : kept.warnings) said += warning + "\n";
  INFO(said);
  CHECK_THAT(said, Catch::Contains("beta/books.xml") && Catch::Contains("not in the library"));
  CHECK_THAT(said, Catch::Contains("loop is a link"));
  CHECK_THAT(said, Catch::Contains("elsewhere is a link"));
  const std::string left = readWholeFile(dir / "out/index.html");
  CHECK_THAT(left, Catch::Contains("gamma/index.html"));
  CHECK_THAT(left, !Catch::Contains("beta/index.html"));
}
