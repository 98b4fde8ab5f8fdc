// Strict reading of TOML files (profiles, style sheets, scenarios): every value is checked for
// its type and range where it is read, and a key nobody read is an error with its line and the
// nearest known key, so a typo never passes silently.
//
//   TomlDocument doc = TomlDocument::load("style.toml");
//   StrictTable root = doc.root();
//   double gutter = root.number("gutter", 0.125, {0, 2});
//   root.finish();   // throws on unknown keys
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"

namespace toml {
inline namespace v3 {
class table;
class node;
}  // namespace v3
}  // namespace toml

namespace gamecomic {

struct NumberRange {
  double min = -1e300;
  double max = 1e300;
};

class StrictTable {
 public:
  StrictTable(const toml::table& table, std::string file, std::string path);

  bool has(const std::string& key) const;
  // Each reader records the key as known; a present value of the wrong type or out of range
  // is an InputError at its line.
  double number(const std::string& key, double fallback, NumberRange range = {});
  long long integer(const std::string& key, long long fallback, NumberRange range = {});
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  // One of the allowed words.
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed);
  // An array of strings, or of whole numbers within the range; empty when absent.
  std::vector<std::string> strings(const std::string& key);
  std::vector<long long> integers(const std::string& key, NumberRange range = {});
  // A TOML date or date-time (2026-12-14, 2026-12-14T20:15:00), or a string holding one;
  // returned as YYYY-MM-DD[Thh:mm:ss]; "" when absent.
  std::string date(const std::string& key);
  std::optional<StrictTable> table(const std::string& key);
  // Tables of an array of tables ([[player]]).
  std::vector<StrictTable> tableArray(const std::string& key);
  // The keys present, in file order, for tables whose keys are data (weights per kind).
  // Marks them all known.
  std::vector<std::string> keys();

  // The place of a key (or of the table itself with an empty key).
  FileLoc loc(const std::string& key = "") const;
  const std::string& file() const { return file_; }
  // Throws InputError for the first key that no reader asked for, with a suggestion.
  void finish() const;
  // Throws an InputError at the key's line.
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  const toml::node* find(const std::string& key);
  std::string qualified(const std::string& key) const;

  const toml::table* table_;
  std::string file_;
  std::string path_;  // dotted path of this table, for messages
  std::vector<std::string> known_;
};

// An owned, parsed TOML file.
class TomlDocument {
 public:
  // Throws InputError with the line of a syntax error, or when the file cannot be read.
  static TomlDocument load(const std::filesystem::path& path);
  static TomlDocument parse(const std::string& text, const std::string& name);
  TomlDocument(TomlDocument&&) noexcept;
  TomlDocument& operator=(TomlDocument&&) noexcept;
  ~TomlDocument();

  StrictTable root() const;
  const std::string& name() const { return name_; }

 private:
  TomlDocument(std::unique_ptr<toml::table> table, std::string name);
  std::unique_ptr<toml::table> table_;
  std::string name_;
};

}  // namespace gamecomic
