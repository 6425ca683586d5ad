# libs/rssi without DDS (unit), then swarm-rssi's DDS shell in process, as a process and on an
# XBee behind a pseudo-terminal.
swarm_add_unit_test(test_rssi SOURCES rssi_core_test.cpp LIBS swarm_rssi)
swarm_add_unit_test(test_rssi_dds SOURCES rssi_dds_test.cpp rssi_process_test.cpp rssi_xbee_test.cpp
  LIBS swarm_rssi_service)
target_include_directories(test_rssi_dds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_dependencies(test_rssi_dds swarm-rssi)
