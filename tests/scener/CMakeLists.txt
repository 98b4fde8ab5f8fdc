gamecomic_add_tests(scener_tests
  SOURCES planted.cpp plot_test.cpp profile_test.cpp scene_cli_test.cpp scened_io_test.cpp
          scener_test.cpp script_test.cpp series_test.cpp
  LIBS gc_scener PkgConfig::CAIRO)
