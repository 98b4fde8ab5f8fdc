gamecomic_add_tests(cli_tests SOURCES cli_test.cpp LIBS gc_log LABEL e2e)

add_test(NAME "install: a moved prefix makes a book from another directory"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
          ${PROJECT_BINARY_DIR}/test-scratch/install ${PROJECT_SOURCE_DIR}/samples/logs/courtyard.xml)

add_test(NAME "install: the runtime package list holds every library the program links"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runtime_packages_test.sh $<TARGET_FILE:gamecomic> ${PROJECT_SOURCE_DIR})
set_tests_properties("install: a moved prefix makes a book from another directory"
  "install: the runtime package list holds every library the program links" PROPERTIES LABELS e2e)
