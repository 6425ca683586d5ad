swarm_add_unit_test(test_dds SOURCES dds_test.cpp idl_schema_test.cpp raw_reader_test.cpp
  drop_counter_test.cpp LIBS swarm_dds)
