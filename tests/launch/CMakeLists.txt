swarm_add_unit_test(test_launch SOURCES launch_file_test.cpp domain_claim_test.cpp supervisor_test.cpp
  LIBS swarm_launch_service)
target_include_directories(test_launch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
