swarm_add_unit_test(test_pso
  SOURCES update_test.cpp engine_test.cpp topology_test.cpp snapshot_test.cpp params_test.cpp
          benchmark_functions_test.cpp fast_path_test.cpp gp_model_test.cpp surrogate_test.cpp
          run_seed_test.cpp prefaulted_allocator_test.cpp remeasure_test.cpp param_table_test.cpp
  LIBS swarm_pso nlohmann_json::nlohmann_json)
