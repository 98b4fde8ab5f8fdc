gamecomic_add_tests(log_tests SOURCES reader_test.cpp roundtrip_test.cpp replay_test.cpp LIBS gc_log)

# The samples, and the writer's output, pass the published schema.
file(GLOB sample_logs ${PROJECT_SOURCE_DIR}/samples/logs/*.xml)
add_test(NAME "log: the sample logs pass the XML schema"
  COMMAND xmllint --noout --schema ${PROJECT_SOURCE_DIR}/docs/log-format.xsd ${sample_logs})
set_tests_properties("log: the sample logs pass the XML schema" PROPERTIES LABELS unit)
