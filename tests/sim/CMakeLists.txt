gamecomic_add_tests(sim_tests SOURCES simulator_test.cpp scenario_test.cpp truth_test.cpp LIBS gc_sim gc_world gc_log)
