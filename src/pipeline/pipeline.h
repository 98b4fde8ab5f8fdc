// The whole book in one go: every stage for several points of view and levels of detail of one
// session log, sharing what they can (one parse, one world, one interaction script, one
// renderer, a panel several books need rendered once), then one gallery over all the books.
//
//   BookRequest request;  request.log = "session.xml";  request.output = "out";
//   BookSummary summary = makeBooks(request);
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace gamecomic::pipeline {

struct BookRequest {
  std::filesystem::path log;
  std::vector<std::string> povs;        // Default: every player of the log
  std::vector<int> levels{1, 2, 3, 4};  // levels of detail
  std::string styleSheet = "classic";   // a shipped style or a file
  std::vector<std::string> formats;     // Default: every format
  std::optional<std::string> style;     // cartoon or focus over the style sheet's
  std::filesystem::path wad;            // Default: the one the log names
  bool anyWad = false;                  // go on when the WAD's SHA-1 is not the log's wad-sha1
  std::filesystem::path cacheDir;       // interaction scripts; empty: no cache
  int jobs = 0;                         // threads; 0: every core
  uint64_t seed = 1;                    // layout's random choices
  bool report = false;                  // write <book>/report.json: book/report.h's figures
  std::filesystem::path truth;          // the simulator's key beats (sim/truth.h); empty: unknown
  std::string date;                     // when the session was played, YYYY-MM-DD[Thh:mm:ss]
  std::filesystem::path output;
};

struct BookSummary {
  struct Made {
    std::string id;  // "green-lod2"
    int frames = 0;
    int pages = 0;
  };
  std::vector<Made> books;
  int panelsRendered = 0;  // pictures rendered and stylized
  int panelsShared = 0;    // pictures another book had already made
  int printsRendered = 0;  // pictures rendered again larger, where a book places them larger
  std::vector<std::string> warnings;
};

// Checks the whole request (the log, the points of view, the levels, the style sheet, the
// formats) before any work, then writes: output/<book>/ for each book (PDF, SVG, PNG, HTML
// reader, CBZ, and report.json when asked, with the
// share of the point of view's key beats shown when request.truth is given), output/index.html, and
// output/stages/ (the scened logs, directing scripts, panels and books, with the Figure 3 plots and
// Figure 6 maps), and last output/books.xml (artifacts/books_record.h). progress gets the stage
// starting now ("rendering green-lod2") and (steps done, steps in all), from the start.
using Progress = std::function<void(const std::string& stage, int done, int total)>;
BookSummary makeBooks(const BookRequest& request, const Progress& progress = {});

}  // namespace gamecomic::pipeline
