// books.xml: what `book` made, read back as written, and the records a library must not follow.
#include "artifacts/books_record.h"

#include <catch2/catch.hpp>

#include "core/error.h"

using namespace gamecomic;

namespace {

BooksRecord sample() {
  BooksRecord record;
  record.log = "duel.xml";
  record.wad = "freedoom2.wad";
  record.map = "MAP07";
  record.seconds = 161.5;
  record.date = "2026-12-14";
  record.players = {{"green", "Green"}, {"p2", "Ghâlib"}};
  BooksRecord::Made book;
  book.id = "green-lod1";
  book.title = "Green's story, level 1";
  book.pov = "green";
  book.povName = "Green";
  book.levelOfDetail = 1;
  book.pages = 3;
  book.reader = "green-lod1/reader/0001.html";
  book.thumbnail = "green-lod1/reader/thumbnail.png";
  book.thumbnailWidth = 240;
  book.thumbnailHeight = 371;
  book.pdf = "green-lod1/green-lod1.pdf";
  record.books = {book};
  return record;
}

}  // namespace

TEST_CASE("a books record reads back as it was written") {
  const BooksRecord written = sample();
  const BooksRecord read = parseBooksRecord(formatBooksRecord(written), "books.xml");
  CHECK(read.log == written.log);
  CHECK(read.map == "MAP07");
  CHECK(read.seconds == 161.5);
  CHECK(read.date == "2026-12-14");
  REQUIRE(read.players.size() == 2);
  CHECK(read.players[1].name == "Ghâlib");
  REQUIRE(read.books.size() == 1);
  CHECK(read.books[0].title == "Green's story, level 1");
  CHECK(read.books[0].thumbnailHeight == 371);
  CHECK(read.books[0].pdf == "green-lod1/green-lod1.pdf");
  CHECK(read.books[0].cbz.empty());
  CHECK(formatBooksRecord(read) == formatBooksRecord(written));
}

TEST_CASE("a books record whose links are percent-encoded climbs or schemes is refused") {
  const std::string text = formatBooksRecord(sample());
  const std::string pdf = "green-lod1/green-lod1.pdf";
  for (const std::string bad : {"%2e%2e/%2E%2E/etc/passwd", "javascript:alert(1)",
                                "javascript%3Aalert(1)", "a/%2e%2e/%2e%2e/b"}) {
    std::string changed = text;
    changed.replace(changed.find(pdf), pdf.size(), bad);
    INFO(bad);
    CHECK_THROWS_WITH(parseBooksRecord(changed, "books.xml"), Catch::Contains("not a path inside"));
  }
}

TEST_CASE("a books record whose links leave its folder is refused at the line") {
  std::string text = formatBooksRecord(sample());
  const std::string pdf = "green-lod1/green-lod1.pdf";
  for (const std::string bad : {"../../etc/passwd", "/etc/passwd", "a\\..\\b"}) {
    std::string changed = text;
    changed.replace(changed.find(pdf), pdf.size(), bad);
    CHECK_THROWS_WITH(parseBooksRecord(changed, "books.xml"),
                      Catch::Contains("books.xml:") && Catch::Contains("not a path inside"));
  }
  std::string badId = text;
  badId.replace(badId.find("id=\"green-lod1\""), 15, "id=\"../x\"");
  CHECK_THROWS_WITH(parseBooksRecord(badId, "books.xml"), Catch::Contains("not a folder name"));
  std::string badRoot = "<?xml version=\"1.0\"?>\n<book format=\"gamecomic-books\" version=\"1\"/>";
  CHECK_THROWS_AS(parseBooksRecord(badRoot, "books.xml"), InputError);
}
