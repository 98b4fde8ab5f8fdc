gamecomic_add_tests(world_tests SOURCES wad_test.cpp level_names_test.cpp wad_digest_test.cpp spatial_test.cpp line_specials_test.cpp freedoom_test.cpp
  LIBS gc_world PkgConfig::CAIRO PkgConfig::FONTCONFIG)
