// Fuzz target: the demo reader, which checks a .lmp file before an engine plays it.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/error.h"
#include "importer/demo.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const gamecomic::importer::Demo demo =
        gamecomic::importer::parseDemo(std::vector<uint8_t>(data, data + size), "fuzz.lmp");
    (void)demo.players();
  } catch (const gamecomic::InputError&) {
  }
  return 0;
}
