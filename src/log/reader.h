// Reading session logs. Strict: a file that is not a valid session log is refused with an
// InputError "FILE:LINE: what is wrong", never half-read.
#pragma once

#include <filesystem>
#include <string>

#include "log/session.h"

namespace gamecomic {

struct LogLimits {
  long maxTicks = 2'000'000;  // about 16 hours at 35 ticks a second
  long maxEntities = 200'000;
  long maxZones = 100'000;
  double maxSeconds = 16 * 3600;  // the longest session: a tick later than this is refused
  // The last tick read, whatever the tick rate: the stages after the reader work tick by tick,
  // so a faster clock makes the longest session shorter. Default: 16 hours at 35 a second.
  long maxLastTick = 16 * 3600 * 35;
  // The longest `text` of an event, in characters: each line is lettered whole, over as many
  // panels as it needs, and a longer one would take minutes to letter.
  long maxTextCharacters = 2'000;
};

Session readSession(const std::filesystem::path& path, const LogLimits& limits = {});
// name is used in messages in place of a path.
Session parseSession(const std::string& text, const std::string& name,
                     const LogLimits& limits = {});

}  // namespace gamecomic
