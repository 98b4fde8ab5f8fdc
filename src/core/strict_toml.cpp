#include "core/strict_toml.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/atomic_file.h"
#include "core/text.h"

namespace gamecomic {

StrictTable::StrictTable(const toml::table& table, std::string file, std::string path)
    : table_(&table), file_(std::move(file)), path_(std::move(path)) {}

std::string StrictTable::qualified(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

FileLoc StrictTable::loc(const std::string& key) const {
  const toml::node* node = key.empty() ? table_ : table_->get(key);
  if (!node) node = table_;
  return FileLoc{file_, static_cast<int>(node->source().begin.line)};
}

void StrictTable::fail(const std::string& key, const std::string& message) const {
  throw InputError(loc(key), "'" + qualified(key) + "': " + message);
}

bool StrictTable::has(const std::string& key) const { return table_->contains(key); }

const toml::node* StrictTable::find(const std::string& key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
  return table_->get(key);
}

namespace {

std::string rangeText(NumberRange range) {
  if (range.min > -1e300 && range.max < 1e300) {
    return "between " + formatNumber(range.min) + " and " + formatNumber(range.max);
  }
  if (range.min > -1e300) return "at least " + formatNumber(range.min);
  return "at most " + formatNumber(range.max);
}

}  // namespace

double StrictTable::number(const std::string& key, double fallback, NumberRange range) {
  const toml::node* node = find(key);
  if (!node) return fallback;
  std::optional<double> value;
  if (const auto* real = node->as_floating_point()) value = real->get();
  if (const auto* whole = node->as_integer()) value = static_cast<double>(whole->get());
  if (!value) fail(key, "expected a number");
  if (!std::isfinite(*value)) fail(key, "expected a finite number, not " + formatNumber(*value));
  if (*value < range.min || *value > range.max) {
    fail(key, "must be " + rangeText(range) + ", not " + formatNumber(*value));
  }
  return *value;
}

long long StrictTable::integer(const std::string& key, long long fallback, NumberRange range) {
  const toml::node* node = find(key);
  if (!node) return fallback;
  const auto* whole = node->as_integer();
  if (!whole) fail(key, "expected a whole number");
  const long long value = whole->get();
  if (static_cast<double>(value) < range.min || static_cast<double>(value) > range.max) {
    fail(key, "must be " + rangeText(range) + ", not " + std::to_string(value));
  }
  return value;
}

bool StrictTable::boolean(const std::string& key, bool fallback) {
  const toml::node* node = find(key);
  if (!node) return fallback;
  const auto* flag = node->as_boolean();
  if (!flag) fail(key, "expected true or false");
  return flag->get();
}

std::string StrictTable::string(const std::string& key, const std::string& fallback) {
  const toml::node* node = find(key);
  if (!node) return fallback;
  const auto* text = node->as_string();
  if (!text) fail(key, "expected a string");
  return text->get();
}

std::string StrictTable::choice(const std::string& key, const std::string& fallback,
                                const std::vector<std::string>& allowed) {
  const std::string value = string(key, fallback);
  if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
    fail(key, "'" + value + "' is not one of " + join(allowed, ", ") + didYouMean(value, allowed));
  }
  return value;
}

std::vector<std::string> StrictTable::strings(const std::string& key) {
  const toml::node* node = find(key);
  std::vector<std::string> out;
  if (!node) return out;
  const auto* array = node->as_array();
  if (!array) fail(key, "expected an array of strings, [\"a\", \"b\"]");
  for (const auto& element : *array) {
    const auto* text = element.as_string();
    if (!text) fail(key, "expected an array of strings, [\"a\", \"b\"]");
    out.push_back(text->get());
  }
  return out;
}

std::vector<long long> StrictTable::integers(const std::string& key, NumberRange range) {
  const toml::node* node = find(key);
  std::vector<long long> out;
  if (!node) return out;
  const auto* array = node->as_array();
  if (!array) fail(key, "expected an array of whole numbers, [1, 2]");
  for (const auto& element : *array) {
    const auto* whole = element.as_integer();
    if (!whole) fail(key, "expected an array of whole numbers, [1, 2]");
    const long long value = whole->get();
    if (static_cast<double>(value) < range.min || static_cast<double>(value) > range.max) {
      fail(key, "each must be " + rangeText(range) + ", not " + std::to_string(value));
    }
    out.push_back(value);
  }
  return out;
}

std::string StrictTable::date(const std::string& key) {
  const toml::node* node = find(key);
  if (!node) return "";
  char text[32];
  if (const auto* day = node->as_date()) {
    const toml::date& d = day->get();
    std::snprintf(text, sizeof text, "%04d-%02d-%02d", d.year, d.month, d.day);
    return text;
  }
  if (const auto* moment = node->as_date_time()) {
    const toml::date_time& t = moment->get();
    // Books carry the local time of the session as it was written; an offset would be lost.
    if (t.offset) {
      fail(key,
           "a date and time with an offset is not taken: give the local time alone, "
           "2026-12-14T20:15:00");
    }
    std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d", t.date.year, t.date.month,
                  t.date.day, t.time.hour, t.time.minute, t.time.second);
    return text;
  }
  const auto* string = node->as_string();
  if (!string || !isIsoDate(string->get()))
    fail(key, "expected a date, 2026-12-14 or 2026-12-14T20:15:00");
  return string->get();
}

std::optional<StrictTable> StrictTable::table(const std::string& key) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  const auto* sub = node->as_table();
  if (!sub) fail(key, "expected a table");
  return StrictTable(*sub, file_, qualified(key));
}

std::vector<StrictTable> StrictTable::tableArray(const std::string& key) {
  const toml::node* node = find(key);
  std::vector<StrictTable> out;
  if (!node) return out;
  const auto* array = node->as_array();
  if (!array) fail(key, "expected an array of tables ([[" + qualified(key) + "]])");
  for (const auto& element : *array) {
    const auto* sub = element.as_table();
    if (!sub) fail(key, "expected an array of tables ([[" + qualified(key) + "]])");
    out.emplace_back(*sub, file_, qualified(key));
  }
  return out;
}

std::vector<std::string> StrictTable::keys() {
  std::vector<std::pair<toml::source_position, std::string>> ordered;
  for (const auto& [key, node] : *table_) {
    ordered.emplace_back(node.source().begin, std::string(key.str()));
  }
  std::sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) {
    return a.first.line != b.first.line ? a.first.line < b.first.line
                                        : a.first.column < b.first.column;
  });
  std::vector<std::string> out;
  for (auto& [position, key] : ordered) {
    known_.push_back(key);
    out.push_back(std::move(key));
  }
  return out;
}

void StrictTable::finish() const {
  for (const auto& [key, node] : *table_) {
    const std::string name(key.str());
    if (std::find(known_.begin(), known_.end(), name) != known_.end()) continue;
    throw InputError(FileLoc{file_, static_cast<int>(node.source().begin.line)},
                     "unknown key '" + qualified(name) + "'" + didYouMean(name, known_));
  }
}

TomlDocument::TomlDocument(std::unique_ptr<toml::table> table, std::string name)
    : table_(std::move(table)), name_(std::move(name)) {}
TomlDocument::TomlDocument(TomlDocument&&) noexcept = default;
TomlDocument& TomlDocument::operator=(TomlDocument&&) noexcept = default;
TomlDocument::~TomlDocument() = default;

TomlDocument TomlDocument::parse(const std::string& text, const std::string& name) {
  try {
    auto table = std::make_unique<toml::table>(toml::parse(text, name));
    return TomlDocument(std::move(table), name);
  } catch (const toml::parse_error& error) {
    throw InputError(FileLoc{name, static_cast<int>(error.source().begin.line)},
                     std::string(error.description()));
  }
}

TomlDocument TomlDocument::load(const std::filesystem::path& path) {
  return parse(readWholeFile(path), path.string());
}

StrictTable TomlDocument::root() const { return StrictTable(*table_, name_, ""); }

}  // namespace gamecomic
