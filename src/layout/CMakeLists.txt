# layout: panels into rows and pages (§8), the book artifact (book.xml).
add_library(gc_layout
  book_xml.cpp
  layout.cpp
  layout_style.cpp)
target_link_libraries(gc_layout PUBLIC gc_core gc_lettering PRIVATE PkgConfig::TINYXML2 gamecomic_warnings)
