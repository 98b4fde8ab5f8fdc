# book: every stage for several points of view and levels of detail, sharing the work.
add_library(gc_book book.cpp)
target_link_libraries(gc_book PUBLIC gc_core PRIVATE gc_publish gc_layout gc_panels gc_director gc_scener gc_world gc_log
  fmt::fmt gamecomic_warnings)
