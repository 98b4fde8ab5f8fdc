// Fuzz target: the session log reader, and the replay of whatever it accepts.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "log/reader.h"
#include "log/replay.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  gamecomic::LogLimits limits;
  limits.maxEntities = 1000;
  limits.maxTicks = 100'000;
  try {
    const gamecomic::Session session = gamecomic::parseSession(text, "fuzz.xml", limits);
    const gamecomic::Replay replay(session, 16);
    if (!session.ticks.empty()) replay.stateAt(session.ticks.back().t / 2);
  } catch (const gamecomic::InputError&) {
  }
  return 0;
}
