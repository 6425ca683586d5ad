swarm_add_unit_test(test_optimizer SOURCES core_test.cpp belief_test.cpp config_test.cpp service_dds_test.cpp
  process_test.cpp LIBS swarm_optimizer_service swarm_experiment)
# The process tests start the executable.
add_dependencies(test_optimizer swarm-optimizer)
