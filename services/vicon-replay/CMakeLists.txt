# swarm-vicon-replay: sends recorded or synthetic Vicon object-stream datagrams over UDP.
add_executable(swarm_vicon_replay main.cpp)
set_target_properties(swarm_vicon_replay PROPERTIES OUTPUT_NAME swarm-vicon-replay)
target_link_libraries(swarm_vicon_replay PRIVATE swarm_devices CLI11::CLI11 swarm_warnings)
