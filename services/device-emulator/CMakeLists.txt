# swarm-device-emulator: the lab's devices in software, read off a launch file (docs/devices.md).
add_library(swarm_device_emulator STATIC src/plan.cpp src/emulator.cpp)
target_include_directories(swarm_device_emulator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_device_emulator PUBLIC swarm_devices swarm_world swarm_core
  swarm_launch_service swarm_gateway_core swarm_rssi_service swarm_localization_service
  PRIVATE swarm_warnings)

add_executable(swarm-device-emulator main.cpp)
set_target_properties(swarm-device-emulator PROPERTIES OUTPUT_NAME swarm-device-emulator)
target_link_libraries(swarm-device-emulator PRIVATE swarm_device_emulator swarm_service swarm_warnings)
