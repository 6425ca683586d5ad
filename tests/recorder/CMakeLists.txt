# libs/recorder without DDS (unit); the recorder as a program is tested by the integration,
# fault and Foxglove tests, which record real searches.
swarm_add_unit_test(test_recorder SOURCES config_test.cpp LIBS swarm_recorder)
