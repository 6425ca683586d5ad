swarm_add_unit_test(test_mapinfo SOURCES mapinfo_test.cpp LIBS swarm_map)
target_include_directories(test_mapinfo PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# The tests run the executable.
add_dependencies(test_mapinfo swarm_mapinfo)
