// What one run of `book` made, for whoever lists many sessions' books later (the library that
// `gamecomic gallery` writes over a batch): the session (its map, players, length, date) and
// each book with the files a gallery links to. `book` writes it last, as books.xml in its output
// folder. The file form is docs/formats/books.md.
//
//   writeBooksRecord(record, output / "books.xml");
//   const BooksRecord record = readBooksRecord("out/duel/books.xml");
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace gamecomic {

inline constexpr int kBooksFormatVersion = 1;

struct BooksRecord {
  struct Player {
    std::string id;
    std::string name;
  };
  struct Made {
    std::string id;  // its folder: "green-lod2"
    std::string title;
    std::string pov;
    std::string povName;
    int levelOfDetail = 0;
    int pages = 0;
    // Relative to the folder books.xml is in; empty when that format was not made.
    std::string reader;
    std::string thumbnail;
    int thumbnailWidth = 0;
    int thumbnailHeight = 0;
    std::string pdf;
    std::string coverPdf;  // the cover spread of a book printed with its cover apart
    std::string cbz;
  };
  std::string source;  // where it was read from, for messages
  std::string log;     // the session log's file name
  std::string wad;
  std::string map;
  double seconds = 0;
  std::string date;  // YYYY-MM-DD[Thh:mm:ss] when known, else empty
  std::vector<Player> players;
  std::vector<Made> books;
};

std::string formatBooksRecord(const BooksRecord& record);
void writeBooksRecord(const BooksRecord& record, const std::filesystem::path& path);

// Strict: unknown elements and attributes, a path that leaves the folder, are InputErrors at
// their line.
BooksRecord parseBooksRecord(const std::string& text, const std::string& name);
BooksRecord readBooksRecord(const std::filesystem::path& path);

}  // namespace gamecomic
