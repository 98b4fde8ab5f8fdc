#include "batch/library.h"

#include <algorithm>

#include "artifacts/books_record.h"
#include "core/error.h"
#include "publish/publish.h"

namespace gamecomic::batch {

namespace fs = std::filesystem;

LibrarySummary writeLibrary(const fs::path& folder) {
  std::error_code error;
  if (!fs::is_directory(folder, error))
    throw UsageError("gallery: " + folder.string() + " is not a folder of books");
  if (fs::exists(folder / "books.xml", error)) {
    throw UsageError("gallery: " + folder.string() +
                     " holds the books of one session, with their own index.html; give the "
                     "folder that holds the sessions' folders");
  }
  std::vector<fs::path> folders;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name[0] == '.' || !entry.is_directory()) continue;
    folders.push_back(entry.path());
  }
  std::sort(folders.begin(), folders.end());
  LibrarySummary summary;
  std::vector<publish::LibrarySession> sessions;
  for (const fs::path& path : folders) {
    const std::string name = path.filename().string();
    if (!fs::is_regular_file(path / "books.xml", error)) {
      // A `book` output folder's own parts, or a folder that holds no books.
      if (name != "assets" && name != "stages")
        summary.warnings.push_back(path.string() + " holds no books.xml: not in the library");
      continue;
    }
    publish::LibrarySession session;
    session.folder = name;
    session.record = readBooksRecord(path / "books.xml");
    session.hasGallery = fs::is_regular_file(path / "index.html", error);
    summary.books += static_cast<int>(session.record.books.size());
    sessions.push_back(std::move(session));
  }
  summary.sessions = static_cast<int>(sessions.size());
  if (sessions.empty())
    summary.warnings.push_back(folder.string() + " holds no session's books yet");
  publish::writeLibraryPage(sessions, publish::dataDir() / "templates" / "html", folder);
  return summary;
}

}  // namespace gamecomic::batch
