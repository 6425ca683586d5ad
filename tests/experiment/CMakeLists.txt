swarm_add_unit_test(test_experiment
  SOURCES runner_test.cpp experiment_file_test.cpp cli_test.cpp reproduction_test.cpp
          obstacle_mover_test.cpp obstacle_file_test.cpp fast_path_test.cpp
          lane_runner_test.cpp advise_test.cpp
  LIBS swarm_experiment swarm_field swarm_planning nlohmann_json::nlohmann_json)
# The command-line tests run the tool.
add_dependencies(test_experiment swarm_experiment_tool)
