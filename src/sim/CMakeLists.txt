# sim: the simulator and logger: bots and monsters playing a scenario in a Doom map.
add_library(gc_sim
  arsenal.cpp
  dialogue.cpp
  scenario.cpp
  simulator.cpp
  truth.cpp)
target_link_libraries(gc_sim PUBLIC gc_log gc_world PRIVATE PkgConfig::TINYXML2 fmt::fmt gamecomic_warnings)
