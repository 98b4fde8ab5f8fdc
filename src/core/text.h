// Small text helpers shared by every reader: strict number parsing, canonical number
// formatting and "did you mean" suggestions.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gamecomic {

// Parses the whole text as a finite number; nullopt for anything else (empty, trailing
// characters, NaN, infinity, out of range).
std::optional<double> parseFiniteNumber(std::string_view text);
// A CSS-like length, "6.625in", "210mm", "12pt", "800px", "1.5cm" or "0", in points; false for
// anything else.
bool parseLength(const std::string& text, double& points);
// Parses the whole text as a decimal integer that fits in int64, optionally with a zero
// fraction ("100.0"); nullopt otherwise (a sign twice, "+-1", included).
std::optional<long long> parseInteger(std::string_view text);

// The shortest decimal form that reads back as the same double ("12", "0.5", "-3.25").
std::string formatNumber(double value);

// The candidate closest to name by edit distance, or "" if none is reasonably close.
std::string nearestName(std::string_view name, const std::vector<std::string>& candidates);
// " (did you mean 'x'?)" or "" when nothing is close.
std::string didYouMean(std::string_view name, const std::vector<std::string>& candidates);

// True for a date "2026-12-13" or a time "2026-12-13T10:20:30" (no zone), as artifacts write them.
bool isIsoDate(const std::string& text);

// The non-empty parts of a comma-separated list: "green,,blue" -> {"green", "blue"}.
std::vector<std::string> splitList(const std::string& text);

// A JSON string literal, quotes included; <, > and & escaped too, so it is inert inside HTML.
std::string jsonQuoted(const std::string& text);

// The text with its first letter a capital: "imp" becomes "Imp".
std::string capitalized(std::string text);
// Joins with a separator: join({"a","b"}, ", ") == "a, b".
std::string join(const std::vector<std::string>& parts, std::string_view separator);

// A relative path as a link: every byte but letters, digits, '-', '.', '_', '~' and '/'
// percent-encoded, so that no part of it reads as a scheme, a query or a fragment:
// urlPath("javascript:x y/index.html") == "javascript%3Ax%20y/index.html".
std::string urlPath(std::string_view path);

// ASCII letters in lower case, every other byte as it is: the key under which names that
// differ only by case (one file on macOS, Windows and exFAT) meet.
std::string asciiLower(std::string_view text);

// Every %XX of the text decoded ("%2e%2e" is ".."); a '%' not followed by two hex digits stays.
std::string percentDecoded(std::string_view text);

// Text from a file made safe to print on a terminal: control characters (but line feeds and
// tabs), DEL and the C1 controls U+0080..U+009F are written as \xNN, so a log cannot clear the
// screen or set the window's title through a message that quotes it.
std::string terminalSafe(std::string_view text);

// What makes text unfit for an XML 1.0 document in UTF-8, or "" when nothing does: a control
// character other than tab, line feed and carriage return ("the control character U+001B"), or
// bytes that are not UTF-8 (overlong forms and surrogates included).
std::string textProblem(std::string_view text);
// The same with where the first problem starts, in bytes; nullopt when there is none.
struct TextProblem {
  size_t offset = 0;
  std::string what;
};
std::optional<TextProblem> findTextProblem(std::string_view text);

// A file or folder name made from an id: ASCII letters, digits and '-' are kept, every other
// byte is '_' and its two hex digits ("a.b" is "a_2Eb"). No separator, no dot, no control
// character, never empty; distinct ids give distinct names.
std::string fileNameFor(std::string_view id);

// A name to put inside other text: when it holds a right-to-left letter (Hebrew, Arabic, …),
// wrapped in the Unicode isolates FSI … PDI, so that it keeps its own direction without
// reordering the text around it ("غرين's story, level 4"); otherwise unchanged.
std::string bidiIsolated(std::string_view name);

}  // namespace gamecomic
