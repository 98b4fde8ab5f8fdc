gamecomic_add_tests(sim_tests SOURCES simulator_test.cpp scenario_test.cpp logger_test.cpp
  mover_test.cpp perception_test.cpp combat_test.cpp inventory_test.cpp bot_test.cpp
  monster_test.cpp chatter_test.cpp LIBS gc_sim gc_world gc_log)
