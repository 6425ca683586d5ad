swarm_add_unit_test(test_sensor SOURCES sensor_model_test.cpp sensor_config_test.cpp
  LIBS swarm_sensor swarm_field)
