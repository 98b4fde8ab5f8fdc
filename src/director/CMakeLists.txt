# director: idioms, transitions and frame directives for interesting scenes (paper §6), and the
# camera solver that turns each directive into a camera (§7, Figures 6 and 7), scoring its
# candidates on views it is handed (artifacts/view_renderer.h).
add_library(gc_director
  camera_solver.cpp
  directing.cpp
  directing_io.cpp
  fights.cpp
  frame_rules.cpp
  director.cpp
  idioms.cpp
  key_beats.cpp
  naming.cpp
  narration.cpp
  pictures.cpp
  wording.cpp)
target_link_libraries(gc_director
  PUBLIC gc_scener gc_artifacts gc_world gc_log gc_core
  PRIVATE PkgConfig::TINYXML2 PkgConfig::CAIRO gamecomic_warnings)
