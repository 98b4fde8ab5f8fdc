pkg_check_modules(GC_TEST_LIBZIP REQUIRED IMPORTED_TARGET libzip)
gamecomic_add_tests(publish_tests SOURCES publish_test.cpp
  LIBS gc_publish gc_test_panels PkgConfig::GC_TEST_LIBZIP)
