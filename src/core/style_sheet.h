// Style sheets (styles/*.toml): the house style of a book, one section per stage.
//
// A style sheet may `extends` another (a shipped style by name, or a file relative to it); the
// sections are merged key by key, the extending file winning. Unknown top-level sections and
// keys are errors with their line and the nearest known name; each stage reads its own section
// through a StrictTable and calls finish() on it, so a typo inside a section is caught there.
//
//   StyleSheet style = StyleSheet::load("classic", {stylesDir});
//   StrictTable page = style.section("page");
//   double k = page.integer("panels-per-row", 4, {1, 8});
//   page.finish();
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/strict_toml.h"

namespace gamecomic {

// The names of the styles in a folder of style sheets (its *.toml files), classic first, the
// rest in alphabetical order; none when the folder cannot be read.
std::vector<std::string> styleNamesIn(const std::filesystem::path& stylesDir);

// Whether a --style-sheet names a file (a path, or a name ending in .toml) rather than a style.
bool namesStyleFile(const std::string& nameOrPath);
// How book.xml records the style sheet it was laid out with: a shipped style by its name, a file
// relative to the folder book.xml is in, so the book finds it wherever it is published from.
std::string recordedStyleSheet(const std::string& nameOrPath, const std::filesystem::path& bookDir);

class StyleSheet {
 public:
  // nameOrPath: a file, or the name of a style in one of searchDirs ("classic" is
  // searchDirs[i]/classic.toml). Throws InputError on a missing file, a syntax error, an
  // unknown section or top-level key, or an `extends` cycle.
  static StyleSheet load(const std::string& nameOrPath,
                         const std::vector<std::filesystem::path>& searchDirs);
  // The same from text; name is used in messages and to resolve a relative `extends`.
  static StyleSheet parse(const std::string& text, const std::string& name,
                          const std::vector<std::filesystem::path>& searchDirs);

  StyleSheet(StyleSheet&&) noexcept;
  StyleSheet& operator=(StyleSheet&&) noexcept;
  ~StyleSheet();

  // Every section a style sheet may have, in the order of the pipeline.
  static const std::vector<std::string>& sectionNames();

  // The merged section (an empty table when no file of the chain has it). REQUIRES: name is
  // one of sectionNames(); the sheet outlives the table. Messages name the most derived file
  // that sets a key of the section and the key's line (StrictTable has one file name per
  // table, so a bad value inherited from a parent shows the parent's line under that name).
  StrictTable section(const std::string& name) const;

  // The style's name: the `name` key, or the stem of the most derived file.
  const std::string& name() const { return name_; }
  // The files read, most derived first.
  const std::vector<std::string>& files() const { return files_; }

  struct Data;  // the merged tables; opaque

 private:
  explicit StyleSheet(std::unique_ptr<Data> data);
  std::unique_ptr<Data> data_;
  std::string name_;
  std::vector<std::string> files_;
};

}  // namespace gamecomic
