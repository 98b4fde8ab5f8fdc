# lettering: balloons on the panels, and the panels artifact (panels.xml) the stage writes.
add_library(gc_lettering
  panel_set.cpp)
target_link_libraries(gc_lettering PUBLIC gc_core PRIVATE PkgConfig::TINYXML2 gamecomic_warnings)

# The letterer: Pango for measuring text, OpenCV for the foreground masks it avoids.
pkg_check_modules(PANGOCAIRO REQUIRED IMPORTED_TARGET pangocairo)
find_package(OpenCVModules REQUIRED COMPONENTS core imgproc)
target_sources(gc_lettering PRIVATE
  letterer.cpp
  panel_entities.cpp
  text_measure.cpp)
target_link_libraries(gc_lettering PUBLIC OpenCV::core PRIVATE OpenCV::imgproc PkgConfig::PANGOCAIRO)
