swarm_add_unit_test(test_planner SOURCES iteration_planner_test.cpp config_test.cpp planner_dds_test.cpp
  planner_process_test.cpp LIBS swarm_planner_service)
target_include_directories(test_planner PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_dependencies(test_planner swarm-planner)
