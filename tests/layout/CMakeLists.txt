# The tree's layout rules (services/ thin over libs/), read from the source tree.
swarm_add_unit_test(test_layout SOURCES layout_test.cpp LIBS)
