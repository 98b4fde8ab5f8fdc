// The engine's trace (docs/formats/trace.md): one record a line, a letter and its fields.
//
//   TraceRecord record = parseTraceLine("D 8 1 1 15", 42);
//   record.kind;       // 'D'
//   record.number(3);  // 15
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace gamecomic::importer {

inline constexpr int kTraceVersion = 1;

// Flags of a thing, as the engine's N record gives them (Doom's mobj flags).
namespace mobjflag {
inline constexpr int64_t kSpecial = 0x1;  // can be picked up
inline constexpr int64_t kShootable = 0x4;
inline constexpr int64_t kMissile = 0x10000;
inline constexpr int64_t kCountKill = 0x400000;  // counts toward the level's kills
}  // namespace mobjflag

struct TraceRecord {
  char kind = 0;  // the letter: T, L, N, M, P, S, A, F, D, K, G, R, U, E, C
  int line = 0;   // the trace's line, for messages
  std::vector<std::string> fields;

  // The field at `index` (after the letter) as a number; throws std::runtime_error naming the
  // trace's line when it is missing or not a whole number.
  int64_t number(size_t index) const;
  const std::string& word(size_t index) const;
};

// Splits a line at spaces. The header line ("gctrace 1") has kind 'H'.
TraceRecord parseTraceLine(std::string_view text, int line);

}  // namespace gamecomic::importer
