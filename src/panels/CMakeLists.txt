# panels: the render stage as a whole: frames rendered, stylized and lettered into panels.
find_package(OpenCVModules REQUIRED COMPONENTS core imgcodecs)
add_library(gc_panels panels.cpp)
target_link_libraries(gc_panels PUBLIC gc_director gc_lettering gc_stylize gc_render gc_world gc_log
  PRIVATE OpenCV::imgcodecs fmt::fmt Threads::Threads gamecomic_warnings)
