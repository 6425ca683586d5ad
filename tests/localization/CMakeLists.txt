# libs/localization: configuration and the vicon backend without DDS (unit), then the service
# with swarm-vicon-replay as real processes on 127.0.0.1 and an in-test DDS reader.
swarm_add_unit_test(test_localization SOURCES config_test.cpp vicon_source_test.cpp
  LIBS swarm_localization swarm_devices)
swarm_add_unit_test(test_localization_process SOURCES vicon_process_test.cpp sim_clock_test.cpp
  LIBS swarm_localization_service swarm_devices swarm_dds)
target_include_directories(test_localization_process PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_dependencies(test_localization_process swarm-localization swarm_vicon_replay)
