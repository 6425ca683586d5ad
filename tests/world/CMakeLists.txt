swarm_add_unit_test(test_world SOURCES world_map_test.cpp LIBS swarm_world)
target_include_directories(test_world PRIVATE ${PROJECT_SOURCE_DIR}/tests)
