# publish: a book into PDF, SVG, PNG, HTML and CBZ, every page painted once by Cairo and Pango.
add_library(gc_publish
  cbz.cpp
  html_gallery.cpp
  image_codec.cpp
  book_matter.cpp
  page_painter.cpp
  pango_text.cpp
  pdf_finish.cpp
  publish.cpp
  publish_style.cpp
  web_fonts.cpp)
target_include_directories(gc_publish SYSTEM PRIVATE ${MUSTACHE_INCLUDE_DIR})
target_link_libraries(gc_publish
  PUBLIC gc_layout gc_artifacts PkgConfig::CAIRO
  PRIVATE PkgConfig::PANGOCAIRO PkgConfig::FONTCONFIG PkgConfig::QPDF PkgConfig::LIBZIP PkgConfig::LIBPNG PkgConfig::LIBJPEG PkgConfig::TINYXML2 Threads::Threads gamecomic_warnings)
# Where the program finds styles/, templates/ and samples/ from its own place (see the top
# CMakeLists.txt); GAMECOMIC_DATA_DIR in the environment overrides it.
target_compile_definitions(gc_publish PRIVATE GAMECOMIC_DATA_FROM_PROGRAM="${GAMECOMIC_DATA_FROM_PROGRAM}")
