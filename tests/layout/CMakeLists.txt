# Panels drawn for tests and benchmarks (no renderer needed), shared with tests/publish.
add_library(gc_test_panels STATIC synthetic_panels.cpp)
target_include_directories(gc_test_panels PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(gc_test_panels PUBLIC gc_artifacts PkgConfig::CAIRO PRIVATE gamecomic_warnings)

gamecomic_add_tests(layout_tests SOURCES layout_test.cpp LIBS gc_layout gc_test_panels)
