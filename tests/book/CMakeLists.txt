gamecomic_add_tests(book_tests SOURCES book_test.cpp LIBS gc_book gc_sim gc_world gc_log)
