# libs/planner without DDS (unit), then swarm-planner's DDS shell in process and as a process.
swarm_add_unit_test(test_planner SOURCES iteration_planner_test.cpp config_test.cpp
  LIBS swarm_planner)
swarm_add_unit_test(test_planner_dds SOURCES planner_dds_test.cpp planner_process_test.cpp
  LIBS swarm_planner_service)
target_include_directories(test_planner_dds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_dependencies(test_planner_dds swarm-planner)
