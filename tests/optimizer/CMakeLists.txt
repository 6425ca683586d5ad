# libs/optimizer without DDS (unit: the core against the engine, the belief, the configuration),
# then swarm-optimizer over DDS in process and as a process.
swarm_add_unit_test(test_optimizer SOURCES core_test.cpp belief_test.cpp config_test.cpp
  LIBS swarm_optimizer swarm_experiment)
swarm_add_unit_test(test_optimizer_dds SOURCES service_dds_test.cpp process_test.cpp
  LIBS swarm_optimizer_service swarm_experiment)
# The process tests start the executable.
add_dependencies(test_optimizer_dds swarm-optimizer)
