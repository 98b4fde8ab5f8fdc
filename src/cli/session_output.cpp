#include "cli/session_output.h"

#include "log/writer.h"
#include "world/wad_digest.h"

namespace gamecomic::cli {

void commitSession(Session& session, const std::vector<KeyBeat>& beats, const world::Wad& wad,
                   AtomicFile& log, std::optional<AtomicFile>& truth) {
  session.world.wadSha1 = world::wadSha1(wad);
  writeSession(session, log.stream());
  if (truth) truth->stream() << formatTruth(truthOf(beats, session.tickrate, session.playerIds()));
  log.commit();
  if (truth) truth->commit();
}

}  // namespace gamecomic::cli
