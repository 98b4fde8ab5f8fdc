gamecomic_add_tests(cli_tests SOURCES cli_test.cpp LIBS gc_log)
