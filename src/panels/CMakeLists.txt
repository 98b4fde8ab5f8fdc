# panels: the render stage as a whole: frames rendered (through the views it is handed),
# stylized and lettered into panels.
add_library(gc_panels panels.cpp)
target_link_libraries(gc_panels PUBLIC gc_director gc_lettering gc_stylize gc_artifacts gc_log
  PRIVATE OpenCV::imgcodecs fmt::fmt Threads::Threads gamecomic_warnings)
