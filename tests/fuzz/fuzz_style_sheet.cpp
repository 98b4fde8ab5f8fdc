// Fuzz target: the style sheet reader (TOML, known sections and keys).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "core/style_sheet.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    gamecomic::StyleSheet::parse(text, "fuzz.toml", {});
  } catch (const gamecomic::InputError&) {
  }
  return 0;
}
