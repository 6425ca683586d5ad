swarm_add_unit_test(test_fieldinfo SOURCES fieldinfo_test.cpp LIBS swarm_fieldinfo)
# The CLI test runs the executable.
add_dependencies(test_fieldinfo swarm_fieldinfo_main)
