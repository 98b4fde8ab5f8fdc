// What a run may do inside its output folder (or any folder it reads as its own): it never follows
// a symbolic link out of it, and it never deletes an input that lies inside a folder it replaces.
//
//   refuseInputsInside({{"the session log", log}}, {output / "green-lod1"});
//   const fs::path stages = folderWithin(output, "stages/green");  // made, no link followed
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace gamecomic {

// Whether `path` is `folder` or lies inside it, once links of their existing parts are
// resolved.
bool liesInside(const std::filesystem::path& path, const std::filesystem::path& folder);

struct NamedInput {
  std::string what;  // "the session log"
  std::filesystem::path path;
};
// Throws InputError naming the first input (an empty path is none) that lies inside one of
// the folders `replaced`, which the run would delete.
void refuseInputsInside(const std::vector<NamedInput>& inputs,
                        const std::vector<std::filesystem::path>& replaced);

// Throws InputError naming the first part of `relative` below `base` that is a symbolic link.
void refuseLinksWithin(const std::filesystem::path& base, const std::filesystem::path& relative);

// The folder base / relative, made with its parents, none of them below base a link.
std::filesystem::path folderWithin(const std::filesystem::path& base,
                                   const std::filesystem::path& relative);

// A folder the run makes beside its outputs (".incoming"), removed however the run ends: done,
// failed, or stopped by a signal.
class ScratchFolder {
 public:
  // Removes what an earlier run left there.
  explicit ScratchFolder(std::filesystem::path path);
  ~ScratchFolder();
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace gamecomic
