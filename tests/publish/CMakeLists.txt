gamecomic_add_tests(publish_tests SOURCES publish_test.cpp
  LIBS gc_publish gc_test_panels PkgConfig::LIBZIP LABEL e2e)
