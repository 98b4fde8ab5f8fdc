# core: what every stage shares (errors, atomic files, random numbers, strict TOML, text).
add_library(gc_core
  atomic_file.cpp
  error.cpp
  file_lock.cpp
  hash.cpp
  interrupt.cpp
  output_paths.cpp
  progress.cpp
  random.cpp
  strict_toml.cpp
  style_sheet.cpp
  svg_ids.cpp
  text.cpp
  xml_fields.cpp)
target_include_directories(gc_core PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(gc_core PUBLIC PkgConfig::TOMLPP PRIVATE PkgConfig::TINYXML2 gamecomic_warnings)
