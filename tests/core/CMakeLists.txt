gamecomic_add_tests(core_tests SOURCES random_test.cpp strict_toml_test.cpp text_test.cpp atomic_file_test.cpp file_lock_test.cpp LIBS gc_core)
