# sim: the simulator and logger: bots and monsters playing a scenario in a Doom map, in parts:
# recording (logger), doors and lifts (mover), perception, combat, inventory, the bot, the
# monster, chatter, movement and placement, over the state they share (game.h).
add_library(gc_sim
  arsenal.cpp
  bot.cpp
  chatter.cpp
  combat.cpp
  dialogue.cpp
  game.cpp
  inventory.cpp
  logger.cpp
  monster.cpp
  mover.cpp
  movement.cpp
  perception.cpp
  placement.cpp
  scenario.cpp
  simulator.cpp)
target_link_libraries(gc_sim PUBLIC gc_artifacts gc_log gc_world PRIVATE PkgConfig::TINYXML2 fmt::fmt gamecomic_warnings)
