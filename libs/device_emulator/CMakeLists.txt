# swarm_device_emulator: the lab's devices in software, read off a launch file (docs/devices.md):
# which devices a launch file's services expect (plan.cpp) and the emulators behind them.
add_library(swarm_device_emulator STATIC src/plan.cpp src/emulator.cpp)
target_include_directories(swarm_device_emulator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_device_emulator PUBLIC swarm_devices swarm_world swarm_core
  PRIVATE swarm_launch swarm_gateway swarm_rssi swarm_localization swarm_warnings)
