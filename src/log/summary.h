// A human summary of a session log, as `gamecomic validate` prints it.
#pragma once

#include <string>

#include "log/session.h"

namespace gamecomic {

// Lines: the world, ticks and seconds, entities by class, events by kind, zones.
std::string summarizeSession(const Session& session);

}  // namespace gamecomic
