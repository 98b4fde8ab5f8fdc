gamecomic_add_tests(pipeline_tests SOURCES pipeline_test.cpp LIBS gc_pipeline gc_sim gc_world gc_log
  OpenCV::imgcodecs LABEL e2e)
