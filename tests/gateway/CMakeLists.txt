swarm_add_unit_test(test_gateway
  SOURCES kinematics_test.cpp executor_test.cpp safety_test.cpp clock_stepper_test.cpp config_test.cpp
  LIBS swarm_gateway_core)
swarm_add_unit_test(test_gateway_dds SOURCES gateway_dds_test.cpp LIBS swarm_gateway_service)
