# swarm_rssi: what swarm-rssi does without DDS: its configuration, the RSSI sources (sim on the
# sensor model, xbee through libs/devices) and the arrival tracker that decides when a robot
# measures. services/rssi wires it to DDS; the launcher and the device emulator read its
# configuration through it.
add_library(swarm_rssi STATIC src/config.cpp src/arrival_tracker.cpp src/sim_rssi_source.cpp
  src/xbee_rssi_source.cpp)
target_include_directories(swarm_rssi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_rssi PUBLIC swarm_world swarm_devices swarm_sensor swarm_pso swarm_idl
  swarm_core PRIVATE swarm_warnings)
