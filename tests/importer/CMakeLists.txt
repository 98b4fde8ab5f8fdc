gamecomic_add_tests(importer_tests SOURCES demo_test.cpp trace_test.cpp importer_test.cpp sync_test.cpp
  LIBS gc_importer gc_world gc_log)
