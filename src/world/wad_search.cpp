#include "world/wad_search.h"

#include <string>
#include <vector>

namespace gamecomic::world {

std::filesystem::path findWad(const std::filesystem::path& named,
                              const std::filesystem::path& besides, const FileLoc& where) {
  if (named.empty()) throw InputError(where, "no WAD is named; give --wad PATH");
  std::vector<std::filesystem::path> candidates{named};
  if (named.is_relative()) {
    if (!besides.empty()) candidates.push_back(besides / named);
    candidates.push_back(std::filesystem::path(kSystemWadFolder) / named.filename());
  }
  for (const auto& candidate : candidates) {
    std::error_code error;
    if (std::filesystem::is_regular_file(candidate, error)) return candidate;
    if (std::filesystem::is_directory(candidate, error)) {
      throw InputError(where, "the WAD '" + named.string() + "' is " + candidate.string() +
                                  ", a folder, not a WAD file; give the file, such as " +
                                  (candidate / "freedoom2.wad").string());
    }
    if (std::filesystem::exists(candidate, error)) {
      throw InputError(where, "the WAD '" + named.string() + "' is " + candidate.string() +
                                  ", not a regular file (a device, a pipe or a socket)");
    }
  }
  std::string looked;
  for (const auto& candidate : candidates)
    looked += (looked.empty() ? "" : ", ") + candidate.string();
  std::string hint = "; give --wad PATH";
  if (named.filename().string().rfind("freedoom", 0) == 0)
    hint += " or install the Debian package freedoom";
  throw InputError(
      where, "the WAD '" + named.string() + "' is not found (looked at " + looked + ")" + hint);
}

}  // namespace gamecomic::world
