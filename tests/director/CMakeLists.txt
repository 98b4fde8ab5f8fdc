# director: idioms and directives on planted stories; the camera solver on a synthetic room with
# synthetic views (no GL, no WAD), and on Freedoom's MAP01 with the GL renderer.
gamecomic_add_tests(director_tests
  SOURCES story_fixture.cpp director_test.cpp directing_io_test.cpp camera_solver_test.cpp
          camera_solver_freedoom_test.cpp direct_cli_test.cpp pictures_test.cpp
  LIBS gc_director gc_render PkgConfig::CAIRO)
target_include_directories(director_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
