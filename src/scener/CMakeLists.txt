# scener: the iHood model (paper §5): a session log seen from one point of view, cut into scenes.
add_library(gc_scener
  interaction_script.cpp
  plot.cpp
  profile.cpp
  scened.cpp
  scened_io.cpp
  scener.cpp
  script_cache.cpp
  series.cpp)
target_link_libraries(gc_scener PUBLIC gc_log gc_core PRIVATE PkgConfig::TINYXML2 PkgConfig::CAIRO gamecomic_warnings)
