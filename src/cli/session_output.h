// What simulate and import write: a session log and, if asked, its key beats, each atomic; the
// log records the WAD's SHA-1. Both are committed once both are written.
#pragma once

#include <optional>
#include <vector>

#include "artifacts/truth.h"
#include "core/atomic_file.h"
#include "log/session.h"
#include "world/wad.h"

namespace gamecomic::cli {

void commitSession(Session& session, const std::vector<KeyBeat>& beats, const world::Wad& wad,
                   AtomicFile& log, std::optional<AtomicFile>& truth);

}  // namespace gamecomic::cli
