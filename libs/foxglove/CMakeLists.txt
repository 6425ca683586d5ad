# swarm_foxglove: the Foxglove WebSocket protocol (v1) as a pure library: subprotocol choice, one
# session per client (JSON and binary frames in and out, no I/O), and the system's topics as
# channels (CDR payloads, omgidl schemas). The dashboard server puts it on a socket.
add_library(swarm_foxglove STATIC src/subprotocol.cpp src/session.cpp src/system_channels.cpp
  src/map_grid.cpp)
target_include_directories(swarm_foxglove PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_foxglove PUBLIC swarm_dds swarm_idl swarm_map PRIVATE nlohmann_json::nlohmann_json
  swarm_warnings)
