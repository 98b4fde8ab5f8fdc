# book: every stage for several points of view and levels of detail, sharing the work.
find_package(OpenCVModules REQUIRED COMPONENTS core imgcodecs)
add_library(gc_book book.cpp report.cpp)
target_link_libraries(gc_book PUBLIC gc_layout gc_lettering gc_sim gc_core
  PRIVATE gc_publish gc_panels gc_director gc_scener gc_world gc_log OpenCV::imgcodecs fmt::fmt gamecomic_warnings)
