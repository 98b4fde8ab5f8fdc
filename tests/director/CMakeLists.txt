gamecomic_add_tests(director_tests
  SOURCES story_fixture.cpp director_test.cpp directing_io_test.cpp camera_solver_test.cpp direct_cli_test.cpp
  LIBS gc_director)
target_include_directories(director_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
