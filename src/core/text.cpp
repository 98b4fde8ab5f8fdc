#include "core/text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <utility>

#include "core/hash.h"

namespace gamecomic {

std::optional<double> parseFiniteNumber(std::string_view text) {
  if (text.empty()) return std::nullopt;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (*begin == '+') ++begin;  // from_chars refuses a leading plus; XML writers may emit one
  if (begin != text.data() && (begin == end || *begin == '-' || *begin == '+')) return std::nullopt;
  double value = 0;
  const auto [ptr, error] = std::from_chars(begin, end, value);
  if (error != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

bool parseLength(const std::string& text, double& points) {
  static const std::vector<std::pair<std::string, double>> units = {
      {"in", 72.0}, {"mm", 72.0 / 25.4}, {"cm", 720.0 / 25.4},
      {"pt", 1.0},  {"pc", 12.0},        {"px", 72.0 / 96.0}};
  for (const auto& [unit, scale] : units) {
    if (text.size() > unit.size() &&
        text.compare(text.size() - unit.size(), unit.size(), unit) == 0) {
      const auto number = parseFiniteNumber(text.substr(0, text.size() - unit.size()));
      if (!number) return false;
      points = *number * scale;
      return true;
    }
  }
  const auto number = parseFiniteNumber(text);
  if (!number || *number != 0) return false;  // only 0 may go without a unit, as in CSS
  points = 0;
  return true;
}

std::optional<long long> parseInteger(std::string_view text) {
  if (text.empty()) return std::nullopt;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (*begin == '+') ++begin;
  if (begin != text.data() && (begin == end || *begin == '-' || *begin == '+')) return std::nullopt;
  long long value = 0;
  const auto [ptr, error] = std::from_chars(begin, end, value);
  if (error != std::errc() || ptr == begin) return std::nullopt;
  // A whole number may be written with a zero fraction: "100.0".
  if (ptr != end) {
    if (*ptr != '.' || ptr + 1 == end) return std::nullopt;
    for (const char* digit = ptr + 1; digit != end; ++digit) {
      if (*digit != '0') return std::nullopt;
    }
  }
  return value;
}

std::string formatNumber(double value) {
  if (value == 0) return "0";  // also turns -0 into 0
  char buffer[64];
  // The shortest digits that read back the same, never in exponent form where a plain number
  // is short enough (a tick of 126000 is "126000", not "1.26e+05").
  const double size = std::fabs(value);
  const auto format =
      size >= 1e-5 && size < 1e15 ? std::chars_format::fixed : std::chars_format::general;
  const auto [ptr, error] = std::to_chars(buffer, buffer + sizeof buffer, value, format);
  if (error != std::errc()) return "0";
  return std::string(buffer, ptr);
}

namespace {

size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string nearestName(std::string_view name, const std::vector<std::string>& candidates) {
  std::string best;
  size_t bestDistance = std::max<size_t>(2, name.size() / 2) + 1;
  for (const auto& candidate : candidates) {
    const size_t distance = editDistance(name, candidate);
    if (distance < bestDistance) {
      bestDistance = distance;
      best = candidate;
    }
  }
  return best;
}

std::string didYouMean(std::string_view name, const std::vector<std::string>& candidates) {
  const std::string nearest = nearestName(name, candidates);
  return nearest.empty() ? std::string() : " (did you mean '" + nearest + "'?)";
}

bool isIsoDate(const std::string& text) {
  const std::string pattern = "dddd-dd-ddTdd:dd:dd";
  if (text.size() != 10 && text.size() != pattern.size()) return false;
  for (size_t i = 0; i < text.size(); ++i) {
    const bool digit = text[i] >= '0' && text[i] <= '9';
    if (pattern[i] == 'd' ? !digit : text[i] != pattern[i]) return false;
  }
  const int month = std::stoi(text.substr(5, 2));
  const int day = std::stoi(text.substr(8, 2));
  return month >= 1 && month <= 12 && day >= 1 && day <= 31;
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (;;) {
    const size_t comma = text.find(',', start);
    std::string part =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!part.empty()) parts.push_back(std::move(part));
    if (comma == std::string::npos) return parts;
    start = comma + 1;
  }
}

std::string capitalized(std::string text) {
  if (!text.empty()) text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
  return text;
}

std::string jsonQuoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '<':
        out += "\\u003c";
        break;
      case '>':
        out += "\\u003e";
        break;
      case '&':
        out += "\\u0026";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned char>(c));
          out += escaped;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string join(const std::vector<std::string>& parts, std::string_view separator) {
  std::string out;
  for (size_t i = 0; i < parts.size(); ++i) {
    if (i) out += separator;
    out += parts[i];
  }
  return out;
}

std::string urlPath(std::string_view path) {
  static const char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (const char c : path) {
    const auto byte = static_cast<unsigned char>(c);
    const bool alphanumeric =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (alphanumeric || c == '-' || c == '.' || c == '_' || c == '~' || c == '/') {
      out += c;
    } else {
      out += '%';
      out += kHex[byte >> 4];
      out += kHex[byte & 15];
    }
  }
  return out;
}

std::string asciiLower(std::string_view text) {
  std::string lower(text);
  for (char& c : lower) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return lower;
}

std::string percentDecoded(std::string_view text) {
  auto hexValue = [](char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    const int high = i + 2 < text.size() && text[i] == '%' ? hexValue(text[i + 1]) : -1;
    const int low = high >= 0 ? hexValue(text[i + 2]) : -1;
    if (low < 0) {
      out += text[i];
      continue;
    }
    out += static_cast<char>(high * 16 + low);
    i += 2;
  }
  return out;
}

std::string terminalSafe(std::string_view text) {
  static const char kHex[] = "0123456789ABCDEF";
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    const auto byte = static_cast<unsigned char>(text[i]);
    // C1 controls are two bytes in UTF-8: 0xC2 0x80..0x9F.
    const bool c1 = byte == 0xC2 && i + 1 < text.size() &&
                    static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
                    static_cast<unsigned char>(text[i + 1]) <= 0x9F;
    if (c1) {
      const auto code = static_cast<unsigned char>(text[++i]);
      out += "\\u00";
      out += kHex[code >> 4];
      out += kHex[code & 0xF];
    } else if ((byte < 0x20 && byte != '\n' && byte != '\t') || byte == 0x7F) {
      out += "\\x";
      out += kHex[byte >> 4];
      out += kHex[byte & 0xF];
    } else {
      out += static_cast<char>(byte);
    }
  }
  return out;
}

std::string fileNameFor(std::string_view id) {
  static const char kHex[] = "0123456789ABCDEF";
  // A longer name is cut (never inside an escape) and the id's digest put after it, so that
  // every name made from it (a book's "-lod4", a batch's ".NAME.partial", a lock) stays well
  // within the 255 bytes file systems take, and within a book id's 100 characters.
  constexpr size_t kMaxName = 80;
  constexpr size_t kKept = kMaxName - 17;  // "-" and 16 hex digits
  std::string name;
  size_t kept = 0;  // the length of the name at the last whole character within kKept
  for (const char c : id) {
    const auto byte = static_cast<unsigned char>(c);
    if ((byte >= 'a' && byte <= 'z') || (byte >= 'A' && byte <= 'Z') ||
        (byte >= '0' && byte <= '9') || byte == '-') {
      name += c;
    } else {
      name += '_';
      name += kHex[byte >> 4];
      name += kHex[byte & 0xF];
    }
    if (name.size() <= kKept) kept = name.size();
  }
  if (name.size() > kMaxName) name = name.substr(0, kept) + "-" + ContentHash().add(id).hex();
  return name.empty() ? "_" : name;
}

std::optional<TextProblem> findTextProblem(std::string_view text) {
  static const char kHex[] = "0123456789ABCDEF";
  for (size_t i = 0; i < text.size();) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte < 0x80) {
      if (byte < 0x20 && byte != '\t' && byte != '\n' && byte != '\r') {
        return TextProblem{
            i, std::string("the control character U+00") + kHex[byte >> 4] + kHex[byte & 0xF]};
      }
      ++i;
      continue;
    }
    // The length of the sequence and the least code point it may stand for.
    const size_t length = byte >= 0xF0 ? 4 : byte >= 0xE0 ? 3 : byte >= 0xC0 ? 2 : 0;
    if (length == 0 || byte > 0xF4 || i + length > text.size())
      return TextProblem{i, "bytes that are not UTF-8"};
    unsigned code = byte & (0x7F >> length);
    for (size_t k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      if ((next & 0xC0) != 0x80) return TextProblem{i, "bytes that are not UTF-8"};
      code = (code << 6) | (next & 0x3F);
    }
    const unsigned least = length == 2 ? 0x80 : length == 3 ? 0x800 : 0x10000;
    if (code < least || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF))
      return TextProblem{i, "bytes that are not UTF-8"};
    i += length;
  }
  return std::nullopt;
}

std::string textProblem(std::string_view text) {
  const auto problem = findTextProblem(text);
  return problem ? problem->what : std::string();
}

namespace {

bool isRightToLeft(unsigned code) {
  return (code >= 0x0590 && code <= 0x08FF) || (code >= 0xFB1D && code <= 0xFDFF) ||
         (code >= 0xFE70 && code <= 0xFEFF) || (code >= 0x10800 && code <= 0x10FFF) ||
         (code >= 0x1E800 && code <= 0x1EFFF);
}

}  // namespace

std::string bidiIsolated(std::string_view name) {
  for (size_t i = 0; i < name.size();) {
    const auto byte = static_cast<unsigned char>(name[i]);
    const size_t length = byte >= 0xF0 ? 4 : byte >= 0xE0 ? 3 : byte >= 0xC0 ? 2 : 1;
    unsigned code = length == 1 ? byte : byte & (0x7F >> length);
    for (size_t k = 1; k < length && i + k < name.size(); ++k)
      code = (code << 6) | (static_cast<unsigned char>(name[i + k]) & 0x3F);
    if (isRightToLeft(code)) return "\u2068" + std::string(name) + "\u2069";
    i += length;
  }
  return std::string(name);
}

}  // namespace gamecomic
