// Parsing the engine's trace lines (see trace.h).
#include "importer/trace.h"

#include <fmt/format.h>

#include <charconv>
#include <stdexcept>

namespace gamecomic::importer {

int64_t TraceRecord::number(size_t index) const {
  const std::string& text = word(index);
  int64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size())
    throw std::runtime_error(
        fmt::format("the engine's trace, line {}: '{}' is not a number", line, text));
  return value;
}

const std::string& TraceRecord::word(size_t index) const {
  if (index >= fields.size())
    throw std::runtime_error(
        fmt::format("the engine's trace, line {}: a '{}' record with {} "
                    "fields, not {}",
                    line, kind, fields.size(), index + 1));
  return fields[index];
}

TraceRecord parseTraceLine(std::string_view text, int line) {
  TraceRecord record;
  record.line = line;
  size_t at = 0;
  bool first = true;
  while (at < text.size()) {
    while (at < text.size() && text[at] == ' ') ++at;
    const size_t end = std::min(text.find(' ', at), text.size());
    if (end == at) break;
    const std::string_view token = text.substr(at, end - at);
    if (first) {
      record.kind = token == "gctrace" ? 'H' : token.size() == 1 ? token[0] : '?';
      first = false;
    } else {
      record.fields.emplace_back(token);
    }
    at = end;
  }
  if (record.kind == '?' || record.kind == 0)
    throw std::runtime_error(
        fmt::format("the engine's trace, line {}: no record '{}'", line, text));
  return record;
}

}  // namespace gamecomic::importer
