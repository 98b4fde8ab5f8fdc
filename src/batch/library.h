// The reduce step of a batch (gamecomic gallery): one library page over every session's books in
// a folder, read only from what the books wrote (each session's books.xml), so it runs after any
// number of shards on any machine that sees the folder.
//
//   const LibrarySummary summary = writeLibrary("out");  // out/index.html
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace gamecomic::batch {

struct LibrarySummary {
  int sessions = 0;
  int books = 0;
  std::vector<std::string> warnings;  // folders that hold no finished books
};

// Writes folder/index.html over the sessions in folder's subfolders (hidden ones aside). A
// books.xml that cannot be read is an InputError naming it and its line. Throws UsageError
// when folder is not a folder.
LibrarySummary writeLibrary(const std::filesystem::path& folder);

}  // namespace gamecomic::batch
