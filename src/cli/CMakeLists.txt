# The program: a thin command line over the stages.
add_executable(gamecomic
  cmd_validate.cpp
  main.cpp)
target_link_libraries(gamecomic PRIVATE gc_log CLI11::CLI11 gamecomic_warnings)
set_target_properties(gamecomic PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
