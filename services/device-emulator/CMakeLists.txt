# swarm-device-emulator: one command line over libs/device_emulator.
add_executable(swarm-device-emulator main.cpp)
set_target_properties(swarm-device-emulator PROPERTIES OUTPUT_NAME swarm-device-emulator)
target_link_libraries(swarm-device-emulator PRIVATE swarm_device_emulator swarm_service swarm_warnings)
