swarm_add_unit_test(test_rssi SOURCES rssi_core_test.cpp rssi_dds_test.cpp rssi_process_test.cpp
  rssi_xbee_test.cpp
  LIBS swarm_rssi_service)
target_include_directories(test_rssi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_dependencies(test_rssi swarm-rssi)
