add_library(swarm_rssi_service STATIC src/config.cpp src/arrival_tracker.cpp src/sim_rssi_source.cpp
  src/xbee_rssi_source.cpp src/service.cpp)
target_include_directories(swarm_rssi_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_rssi_service PUBLIC swarm_service swarm_world swarm_dds swarm_devices swarm_sensor swarm_pso swarm_core
  PRIVATE swarm_warnings)

add_executable(swarm-rssi main.cpp)
set_target_properties(swarm-rssi PROPERTIES OUTPUT_NAME swarm-rssi)
target_link_libraries(swarm-rssi PRIVATE swarm_rssi_service swarm_warnings)
