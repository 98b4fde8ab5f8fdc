# publish: a book into PDF, SVG, PNG, HTML and CBZ, every page painted once by Cairo and Pango.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf cairo-svg cairo-png)
pkg_check_modules(PANGOCAIRO REQUIRED IMPORTED_TARGET pangocairo)
pkg_check_modules(QPDF REQUIRED IMPORTED_TARGET libqpdf)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(LIBJPEG REQUIRED IMPORTED_TARGET libjpeg)
find_path(MUSTACHE_INCLUDE_DIR kainjow/mustache.hpp REQUIRED)

add_library(gc_publish
  cbz.cpp
  html_gallery.cpp
  image_codec.cpp
  page_painter.cpp
  pdf_finish.cpp
  publish.cpp
  publish_style.cpp)
target_include_directories(gc_publish SYSTEM PRIVATE ${MUSTACHE_INCLUDE_DIR})
target_link_libraries(gc_publish
  PUBLIC gc_layout PkgConfig::CAIRO
  PRIVATE PkgConfig::PANGOCAIRO PkgConfig::QPDF PkgConfig::LIBZIP PkgConfig::LIBPNG PkgConfig::LIBJPEG PkgConfig::TINYXML2 Threads::Threads gamecomic_warnings)
# Where a program run from the build tree finds styles/ and templates/ (GAMECOMIC_DATA_DIR in
# the environment overrides it).
target_compile_definitions(gc_publish PUBLIC GAMECOMIC_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}")
