swarm_add_unit_test(test_plot SOURCES svg_test.cpp LIBS swarm_plot)
