// The simulator, which is also the logger (paper §4): plays a scenario in a Doom map with bots
// and monsters at 35 tics a second and records what happens as a session log.
//
//   const world::World world = world::loadWorld(wadPath, scenario.map);
//   SimulationResult result = simulate(scenario, world, "freedoom2.wad");
//   writeSessionFile(result.session, "session.xml");
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "artifacts/truth.h"
#include "log/session.h"
#include "sim/scenario.h"
#include "world/world.h"

namespace gamecomic::sim {

inline constexpr int kTicsPerSecond = 35;

struct SimulationResult {
  Session session;
  std::vector<KeyBeat> truth;  // in tick order
};

// Plays the scenario. wadLabel is what the log's <world wad=…> records. progress, when set,
// is called with (tics done, tics in all) now and then.
SimulationResult simulate(const Scenario& scenario, const world::World& world,
                          const std::string& wadLabel,
                          const std::function<void(int, int)>& progress = {});

}  // namespace gamecomic::sim
