// Playing a demo in the engine and mapping its trace (see importer.h).
#include "importer/importer.h"

#include <fmt/format.h>

#include <set>
#include <stdexcept>

#include "importer/engine.h"
#include "importer/mapper.h"
#include "importer/trace.h"
#include "log/player_colors.h"
#include "world/world.h"

namespace gamecomic::importer {
namespace {

// The kills the log credits each player with, counted as the engine counts them: a kill of a
// monster that counts toward the level's total, by the player; in a single-player game every
// such death, whoever caused it, is the player's.
std::vector<int> killsInLog(const ImportResult& result, const std::set<std::string>& counted,
                            bool singlePlayer) {
  const Session& session = result.session;
  std::vector<int> kills(result.engine.size(), 0);
  std::vector<int> slotOf(session.entities.size(), -1);
  for (size_t i = 0; i < result.engine.size(); ++i) {
    const int entity =
        session.findEntity(playerColorInfo(static_cast<PlayerColor>(result.engine[i].slot)).name);
    if (entity >= 0) slotOf[static_cast<size_t>(entity)] = static_cast<int>(i);
  }
  for (const Tick& tick : session.ticks) {
    for (const Event& event : tick.events) {
      const int victim = event.kind == "die" ? event.a : event.kind == "kill" ? event.b : -1;
      if (victim < 0 || !counted.count(session.entities[static_cast<size_t>(victim)].id)) continue;
      if (singlePlayer && event.kind == "die" && !kills.empty()) {
        ++kills[0];
      } else if (!singlePlayer && event.kind == "kill" &&
                 slotOf[static_cast<size_t>(event.a)] >= 0) {
        ++kills[static_cast<size_t>(slotOf[static_cast<size_t>(event.a)])];
      }
    }
  }
  return kills;
}

}  // namespace

ImportResult importDemo(const Demo& demo, const world::Wad& wad,
                        const std::filesystem::path& wadPath, const std::string& wadLabel,
                        const std::filesystem::path& engine,
                        const std::function<void(int, int)>& progress) {
  requirePlayableIn(demo, wad);
  const std::string mapName = demo.mapName(wad);
  const world::World world = world::loadWorld(wad, mapName, world::Navigation::kSkipped);
  ImportResult result;
  Session& session = result.session;
  session.world = {"doom", wadLabel, "", world.map.name, {}};
  for (const world::Zone& zone : world.zones.zones)
    session.zones.push_back({zone.id, zone.name, zone.outdoor, {}});

  EngineProcess process(engine, wadPath, demo);
  TraceMapper mapper(demo, world, result);
  std::string line;
  int number = 0;
  int reported = -1;
  while (process.nextLine(line)) {
    if (!mapper.take(parseTraceLine(line, ++number))) break;
    if (progress && mapper.tic() / 35 != reported) {
      reported = mapper.tic() / 35;
      progress(mapper.tic(), demo.tics);
    }
  }
  process.stop();
  if (!mapper.complete()) {
    const std::string said = process.lastMessage();
    if (mapper.tic() < 0) {
      throw InputError(FileLoc{demo.source, 0},
                       fmt::format("the engine could not play it in {}: {}", wad.label(),
                                   said.empty() ? "it stopped without a word" : said));
    }
    throw std::runtime_error(fmt::format("the engine stopped at tic {} of {}: {}", mapper.tic(),
                                         demo.source, said.empty() ? "without a word" : said));
  }
  mapper.finish();
  std::set<std::string> counted;
  for (int entity : mapper.countedKills())
    counted.insert(session.entities[static_cast<size_t>(entity)].id);
  result.logKills = killsInLog(result, counted, !demo.multiplayer());
  return result;
}

}  // namespace gamecomic::importer
