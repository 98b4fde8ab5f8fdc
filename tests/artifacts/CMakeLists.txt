# artifacts: the truth file's form (panels.xml and book.xml are read back in the lettering,
# layout and publish tests, which make them).
gamecomic_add_tests(artifacts_tests SOURCES books_record_test.cpp truth_test.cpp LIBS gc_artifacts)
