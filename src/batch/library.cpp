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
  LibrarySummary summary;
  std::vector<fs::path> folders;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code kind;
    if (it->is_symlink(kind)) {
      // A link may lead anywhere, or round in a loop: the library lists what lies inside it.
      summary.warnings.push_back(it->path().string() + " is a link: not in the library");
      continue;
    }
    if (it->is_directory(kind)) folders.push_back(it->path());
  }
  if (error) throw InputError({folder.string(), 0}, "cannot be read (" + error.message() + ")");
  std::sort(folders.begin(), folders.end());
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
    try {
      session.record = readBooksRecord(path / "books.xml");
    } catch (const InputError& bad) {
      // One session's broken record costs that session, not the library.
      summary.warnings.push_back(std::string(bad.what()) + ": not in the library");
      continue;
    }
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
