# A synthetic frame shared by the stylize and lettering tests.
add_library(gc_test_frames STATIC synthetic_frame.cpp)
target_link_libraries(gc_test_frames PUBLIC gc_core PRIVATE gamecomic_warnings)
target_include_directories(gc_test_frames PUBLIC ${PROJECT_SOURCE_DIR}/tests)

gamecomic_add_tests(stylize_tests SOURCES stylize_test.cpp LIBS gc_stylize gc_test_frames)
