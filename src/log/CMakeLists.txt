# log: the session log (docs/log-format.md): typed model, strict reader, canonical writer, replay.
add_library(gc_log
  player_colors.cpp
  reader.cpp
  replay.cpp
  session.cpp
  summary.cpp
  writer.cpp)
target_link_libraries(gc_log PUBLIC gc_core PRIVATE pugixml::pugixml PkgConfig::TINYXML2 fmt::fmt gamecomic_warnings)
