swarm_add_unit_test(test_planner SOURCES iteration_planner_test.cpp config_test.cpp planner_dds_test.cpp
  LIBS swarm_planner_service)
