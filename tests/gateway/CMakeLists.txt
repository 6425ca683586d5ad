# Core tests (no DDS), the in-process DDS tests, and the process-level tests of swarm-gateway.
swarm_add_unit_test(test_gateway
  SOURCES executor_test.cpp walk_executor_test.cpp safety_test.cpp clock_stepper_test.cpp config_test.cpp
  xbee_backend_test.cpp floor_watch_test.cpp
  LIBS swarm_gateway)
swarm_add_unit_test(test_gateway_dds SOURCES gateway_dds_test.cpp LIBS swarm_gateway_service)
target_include_directories(test_gateway_dds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
swarm_add_unit_test(test_gateway_process SOURCES process_test.cpp LIBS swarm_core)
target_include_directories(test_gateway_process PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_dependencies(test_gateway_process swarm-gateway)
