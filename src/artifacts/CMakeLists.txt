# artifacts: the file types stages hand each other (frame buffers, panels.xml, book.xml, the
# truth file), the camera they share, and the interface in front of the renderer.
add_library(gc_artifacts
  book_xml.cpp
  books_record.cpp
  camera.cpp
  panel_set.cpp
  truth.cpp)
target_link_libraries(gc_artifacts PUBLIC gc_core glm::glm PRIVATE PkgConfig::TINYXML2 gamecomic_warnings)
