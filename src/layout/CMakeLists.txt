# layout: panels into rows and pages (§8), written as a book (artifacts/book.h).
add_library(gc_layout
  end_matter.cpp
  layout.cpp
  layout_style.cpp)
target_link_libraries(gc_layout PUBLIC gc_artifacts gc_core PRIVATE gamecomic_warnings)
