pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
gamecomic_add_tests(world_tests SOURCES wad_test.cpp spatial_test.cpp freedoom_test.cpp
  LIBS gc_world PkgConfig::CAIRO PkgConfig::FONTCONFIG)
