# panels: the render stage on synthetic views: files, lettering, text carried on, the cache.
gamecomic_add_tests(panels_tests SOURCES panels_test.cpp LIBS gc_panels LABEL e2e)
