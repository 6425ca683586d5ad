swarm_add_unit_test(test_field
  SOURCES grid_field_test.cpp survey_test.cpp bad_input_test.cpp cross_validation_test.cpp
          theoretical_test.cpp synthetic_test.cpp grid_csv_test.cpp field_config_test.cpp
  LIBS swarm_field)
