# lettering: balloon sizing, splitting and placement; the panel's entities from the id buffer.
gamecomic_add_tests(lettering_tests SOURCES lettering_test.cpp LIBS gc_lettering gc_stylize gc_test_frames)
