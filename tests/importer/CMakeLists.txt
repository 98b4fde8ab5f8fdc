gamecomic_add_tests(importer_tests SOURCES demo_test.cpp trace_test.cpp mapper_test.cpp importer_test.cpp sync_test.cpp
  LIBS gc_importer gc_world gc_log LABEL e2e)

# The engine is built once: a second build with the same patch fetches and builds nothing.
add_test(NAME "engine: a second build of the engine fetches and builds nothing"
  COMMAND ${PROJECT_SOURCE_DIR}/engine/build.sh ${PROJECT_BINARY_DIR})
set_tests_properties("engine: a second build of the engine fetches and builds nothing"
  PROPERTIES PASS_REGULAR_EXPRESSION "is up to date" FAIL_REGULAR_EXPRESSION "fetching|building"
  LABELS e2e)
