// Output folders checked for links and for inputs inside them (see output_paths.h).
#include "core/output_paths.h"

#include "core/error.h"

namespace gamecomic {

namespace fs = std::filesystem;

bool liesInside(const fs::path& path, const fs::path& folder) {
  std::error_code error;
  const fs::path inner = fs::weakly_canonical(fs::absolute(path), error);
  const fs::path outer = fs::weakly_canonical(fs::absolute(folder), error);
  if (error) return false;
  auto part = inner.begin();
  for (auto it = outer.begin(); it != outer.end(); ++it, ++part) {
    if (it->empty()) continue;  // the trailing separator of a folder
    if (part == inner.end() || *part != *it) return false;
  }
  return true;
}

void refuseInputsInside(const std::vector<NamedInput>& inputs,
                        const std::vector<fs::path>& replaced) {
  for (const NamedInput& input : inputs) {
    if (input.path.empty()) continue;
    for (const fs::path& folder : replaced) {
      if (!liesInside(input.path, folder)) continue;
      throw InputError({input.path.string(), 0},
                       input.what + " lies inside " + folder.string() +
                           ", which this run replaces whole; keep it outside the output folder");
    }
  }
}

void refuseLinksWithin(const fs::path& base, const fs::path& relative) {
  fs::path at = base;
  for (const fs::path& part : relative) {
    at /= part;
    std::error_code error;
    if (fs::is_symlink(fs::symlink_status(at, error))) {
      throw InputError({at.string(), 0}, "is a symbolic link, and none is followed inside " +
                                             base.string() + " (remove it)");
    }
  }
}

fs::path folderWithin(const fs::path& base, const fs::path& relative) {
  refuseLinksWithin(base, relative);
  fs::create_directories(base / relative);
  return base / relative;
}

ScratchFolder::ScratchFolder(fs::path path) : path_(std::move(path)) { fs::remove_all(path_); }

ScratchFolder::~ScratchFolder() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

}  // namespace gamecomic
