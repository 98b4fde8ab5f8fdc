# The program: a thin command line over the stages.
add_executable(gamecomic
  cmd_batch.cpp
  cmd_book.cpp
  cmd_direct.cpp
  cmd_import.cpp
  cmd_layout.cpp
  cmd_publish.cpp
  cmd_render.cpp
  cmd_scene.cpp
  cmd_simulate.cpp
  cmd_snapshot.cpp
  cmd_validate.cpp
  main.cpp
  session_output.cpp
  style_words.cpp)
target_link_libraries(gamecomic PRIVATE gc_log gc_render gc_sim gc_importer gc_scener gc_director gc_panels gc_layout gc_publish gc_pipeline gc_batch CLI11::CLI11 gamecomic_warnings)
set_target_properties(gamecomic PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
