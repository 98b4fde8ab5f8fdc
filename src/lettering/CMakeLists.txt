# lettering: balloons on the panels: Pango for measuring text, OpenCV for the foreground masks
# they avoid.
add_library(gc_lettering
  letterer.cpp
  panel_entities.cpp
  text_measure.cpp)
target_link_libraries(gc_lettering PUBLIC gc_artifacts gc_core OpenCV::core
  PRIVATE OpenCV::imgproc PkgConfig::PANGOCAIRO gamecomic_warnings)
