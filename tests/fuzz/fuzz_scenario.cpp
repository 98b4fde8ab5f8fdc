// Fuzz target: the scenario reader (TOML: players, lines, mode, seconds …).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "sim/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    gamecomic::sim::parseScenario(text, "fuzz.toml");
  } catch (const gamecomic::InputError&) {
  }
  return 0;
}
