# Tests mirror src/: one Catch2 program per module, each test case registered with CTest.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(gc_test_main STATIC support/catch_main.cpp)
target_link_libraries(gc_test_main PUBLIC Catch2::Catch2)
target_compile_definitions(gc_test_main PRIVATE GAMECOMIC_BUILD_DATA_DIR="${PROJECT_BINARY_DIR}/share/gamecomic")

add_library(gc_test_support STATIC support/synthetic_log.cpp support/synthetic_views.cpp support/test_paths.cpp)
target_include_directories(gc_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(gc_test_support PUBLIC
  GAMECOMIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GAMECOMIC_BINARY="$<TARGET_FILE:gamecomic>")
target_link_libraries(gc_test_support PUBLIC gc_artifacts gc_log PRIVATE gamecomic_warnings)

# Every test has a label: `unit` (a module on its own, seconds in all), `e2e` (the program, the
# stages together, the browsers and PDF tools a reader uses) or `fuzz` (the fuzzers' saved
# inputs); `ctest -L unit` runs one kind, `./run.sh test unit` too.
# gamecomic_add_tests(NAME SOURCES sources... LIBS libs... [LABEL e2e]): a test program for one
# module, labelled unit unless it says otherwise.
function(gamecomic_add_tests name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE gc_test_main gc_test_support ${ARG_LIBS} gamecomic_warnings)
  add_dependencies(${name} gamecomic)
  catch_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} TEST_PREFIX "${name}: "
    PROPERTIES LABELS ${ARG_LABEL})
endfunction()

add_subdirectory(core)
add_subdirectory(artifacts)
add_subdirectory(log)
add_subdirectory(world)
add_subdirectory(render)
add_subdirectory(sim)
add_subdirectory(importer)
add_subdirectory(scener)
add_subdirectory(director)
add_subdirectory(stylize)
add_subdirectory(lettering)
add_subdirectory(panels)
add_subdirectory(layout)
add_subdirectory(publish)
add_subdirectory(pipeline)
add_subdirectory(batch)
add_subdirectory(cli)
add_subdirectory(fuzz)

add_test(NAME "layering: every stage includes only the stages before it"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.sh ${PROJECT_SOURCE_DIR})
set_tests_properties("layering: every stage includes only the stages before it" PROPERTIES LABELS unit)
