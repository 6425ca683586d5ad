# Whole-process tests: real executables, real DDS between processes, real SQLite files.
swarm_add_unit_test(test_integration SOURCES slice_test.cpp bad_input_test.cpp
  survey_export_test.cpp drops_test.cpp
  LIBS swarm_recording swarm_dds swarm_core)
target_include_directories(test_integration PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_dependencies(test_integration swarm-localization swarm-recorder swarm-monitor swarm-launch
  swarm-dashboard
  swarm_experiment_tool)
