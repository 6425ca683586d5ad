swarm_add_unit_test(test_core SOURCES config_test.cpp log_throttle_test.cpp random_test.cpp LIBS swarm_core)
